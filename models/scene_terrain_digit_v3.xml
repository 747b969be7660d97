<!-- The world for terrain experiments with Digit v3 (models/digit_v3.xml): models/scene_terrain.xml
     (its comments say how the terrain is made in code, sim::ApplyWorld) with the public model's
     ground friction, and the stand keyframe of models/scene_digit_v3.xml (a test keeps the two
     equal). -->
<mujoco model="digit_v3_terrain">
  <include file="digit_v3.xml"/>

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
          contype="1" conaffinity="2" friction="0.7 0.01 0.005" condim="3"/>
    <geom name="floor" type="plane" size="0 0 0.05" pos="0 0 -3.2" material="grid" contype="1"
          conaffinity="2" friction="0.7 0.01 0.005" condim="3"/>
    <!-- Slopes, cross slopes, steps and the level ground are these two boxes instead (placed in
         code; the height field is then switched off): MuJoCo 2.2's box-on-height-field contact
         made even a level walk irregular. Parked below the floor, not colliding, until used. -->
    <geom name="terrain_level" type="box" size="1 1 0.5" pos="0 0 -20" material="grid"
          contype="0" conaffinity="0" friction="0.7 0.01 0.005" condim="3"/>
    <geom name="terrain_shape" type="box" size="1 1 0.5" pos="0 0 -20" material="grid"
          contype="0" conaffinity="0" friction="0.7 0.01 0.005" condim="3"/>
  </worldbody>

  <!-- Standing, as in scene_digit_v3.xml. -->
  <keyframe>
    <key name="stand" qpos="0 0 0.996311008 1 0 0 0 0.33302 -0.026618 0.19237 0.993410247 -0.00104095435 0.00182452979 0.114593495 0.228971 0.001485 -0.231359929 0.000456 -0.0361272235 0.989175464 0.14548827 0.00292300542 0.0188817359 0.00647300862 0.988086859 0.153853686 -0.00123039493 -0.003447897 0.0224950639 -0.048744577 -0.105543 0.894853 -0.008638 0.34478 -0.33302 0.02662 -0.192382 0.993410179 0.00104490154 0.00182406542 -0.114594052 -0.228971 -0.001486 0.231358846 -0.000453 0.0361367157 0.989175598 -0.14548672 0.00292350548 -0.0188865808 -0.00648240317 0.988087564 -0.153849047 -0.00123086317 0.00345271218 -0.0225048969 0.0487445744 0.105445 -0.89489 0.00886 -0.344723"/>
  </keyframe>
</mujoco>
