<!-- The world lipwalk walks in: the Digit-like robot on a flat floor, and its standing pose. -->
<mujoco model="digit_like_scene">
  <include file="digit_like.xml"/>

  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
    <global offwidth="1280" offheight="720"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512"
             rgb1="0.82 0.84 0.86" rgb2="0.70 0.72 0.75"/>
    <material name="grid" texture="grid" texrepeat="1 1" texuniform="true" reflectance="0.05"/>
  </asset>

  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" contype="1" conaffinity="2"
          friction="1.0 0.02 0.002" condim="3"/>
  </worldbody>

  <!-- Standing: knees bent 44 deg, hips and ankles 22 deg, feet level under the hips; elbows bent.
       qpos order: base (7), left arm (4), right arm (4), left leg (6), right leg (6). -->
  <keyframe>
    <key name="stand" qpos="0 0 1.0030 1 0 0 0
                            0 0 0 0.5   0 0 0 0.5
                            0 0 0.384 0.768 0.384 0
                            0 0 0.384 0.768 0.384 0"/>
  </keyframe>
</mujoco>
