<!-- The world for terrain experiments: the Digit-like robot on the configuration's
     world.terrain, made in code (sim::ApplyWorld): seeded bumps on a height field; a slope, a
     cross slope, a step or level ground from the two boxes below, after a flat start area.
     The field spans x in [-2, 12] m, y in [-2, 2] m on a 2 cm grid, heights in [-3, 3] m (a 20 deg slope rises 2.9 m over 8 m)
     (normalized data 0.5 is z = 0). The plane "floor" lies below it (the runner needs a floor
     geom; it only catches a robot that leaves the field). -->
<mujoco model="digit_like_terrain">
  <include file="digit_like.xml"/>

  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
    <global offwidth="1280" offheight="720"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512"
             rgb1="0.82 0.84 0.86" rgb2="0.70 0.72 0.75"/>
    <material name="grid" texture="grid" texrepeat="1 1" texuniform="true" reflectance="0.05"/>
    <hfield name="terrain" nrow="201" ncol="701" size="7 2 6 0.1"/>
  </asset>

  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="terrain" type="hfield" hfield="terrain" pos="5 0 -3" material="grid"
          contype="1" conaffinity="2" friction="1.0 0.02 0.002" condim="3"/>
    <geom name="floor" type="plane" size="0 0 0.05" pos="0 0 -3.2" material="grid" contype="1"
          conaffinity="2" friction="1.0 0.02 0.002" condim="3"/>
    <!-- Slopes, cross slopes, steps and the level ground are these two boxes instead (placed in
         code; the height field is then switched off): MuJoCo 2.2's box-on-height-field contact
         made even a level walk irregular. Parked below the floor, not colliding, until used. -->
    <geom name="terrain_level" type="box" size="1 1 0.5" pos="0 0 -20" material="grid"
          contype="0" conaffinity="0" friction="1.0 0.02 0.002" condim="3"/>
    <geom name="terrain_shape" type="box" size="1 1 0.5" pos="0 0 -20" material="grid"
          contype="0" conaffinity="0" friction="1.0 0.02 0.002" condim="3"/>
  </worldbody>

  <!-- Standing, as in scene.xml. -->
  <keyframe>
    <key name="stand" qpos="0 0 1.0030 1 0 0 0
                            0 0 0 0.5   0 0 0 0.5
                            0 0 0.384 0.768 0.384 0
                            0 0 0.384 0.768 0.384 0"/>
  </keyframe>
</mujoco>
