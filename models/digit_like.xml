<!--
  lipwalk's Digit-like biped, written for lipwalk from the public Digit v3 facts (masses, lengths,
  joint spans, motor torque limits, armature) with primitive geometry only. Open chains: the shin
  spring, tarsus parallelogram and toe rods of the real robot are left out; the two toe motors
  become direct ankle pitch / ankle roll actuators with the toe motors' torque limit.

  Conventions (both legs; the right side mirrors the left):
    hip_roll  axis +x, hip_yaw axis +z,
    hip_pitch axis -y (positive swings the thigh forward),
    knee      axis +y (positive bends the knee; 0 is a straight leg),
    ankle_pitch axis -y (positive lifts the toe), ankle_roll axis +x.
  Joint ranges keep Digit's spans, re-zeroed to these conventions where Digit's zero differs.
  Collision: robot geoms contype 2 / conaffinity 1, floor contype 1 / conaffinity 2, so the robot
  touches the floor but never itself (the feet cannot catch each other).
-->
<mujoco model="digit_like">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.0005" solver="Newton" iterations="50" tolerance="1e-10" integrator="Euler"/>

  <default>
    <joint damping="1" frictionloss="0" limited="true"/>
    <geom contype="0" conaffinity="0" condim="3" solref="0.005 1" rgba="0.55 0.57 0.62 1"/>
    <motor ctrllimited="true"/>
    <default class="collision">
      <geom contype="2" conaffinity="1" friction="1.0 0.02 0.002"/>
    </default>
    <default class="arm">
      <joint damping="2"/>
    </default>
  </default>

  <worldbody>
    <body name="torso" pos="0 0 1.0025">
      <freejoint name="base"/>
      <site name="torso_imu" pos="0 0 0" size="0.01"/>
      <!-- 14.9 kg torso (Digit: 15.0; 0.1 kg less brings the total to 47.9 kg); the battery and computers sit high, as on Digit. -->
      <inertial pos="0 0 0.25" mass="14.9" diaginertia="0.41 0.36 0.15"/>
      <geom name="torso_box" class="collision" type="box" pos="0 0 0.24" size="0.09 0.14 0.22" mass="0"
            rgba="0.35 0.38 0.45 1"/>
      <geom name="pelvis" type="box" pos="0 0 0.0" size="0.06 0.11 0.04" mass="0"/>

      <!-- Arms: shoulder roll, pitch, yaw, elbow (actuated, held at a posture while walking). -->
      <body name="left_shoulder_roll_link" pos="0 0.14 0.40">
        <joint name="left_shoulder_roll" class="arm" axis="1 0 0" range="-75 75" armature="0.174"/>
        <geom type="sphere" size="0.04" mass="0.54"/>
        <body name="left_shoulder_pitch_link" pos="0 0.03 0">
          <joint name="left_shoulder_pitch" class="arm" axis="0 -1 0" range="-145 145" armature="0.174"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.05" size="0.04" mass="1.44"/>
          <body name="left_upper_arm" pos="0 0 -0.05">
            <joint name="left_shoulder_yaw" class="arm" axis="0 0 1" range="-100 100" armature="0.068"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.22" size="0.035" mass="1.07"/>
            <body name="left_forearm" pos="0 0 -0.22">
              <joint name="left_elbow" class="arm" axis="0 -1 0" range="-77.5 77.5" armature="0.174"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.24" size="0.03" mass="0.55"/>
            </body>
          </body>
        </body>
      </body>
      <body name="right_shoulder_roll_link" pos="0 -0.14 0.40">
        <joint name="right_shoulder_roll" class="arm" axis="1 0 0" range="-75 75" armature="0.174"/>
        <geom type="sphere" size="0.04" mass="0.54"/>
        <body name="right_shoulder_pitch_link" pos="0 -0.03 0">
          <joint name="right_shoulder_pitch" class="arm" axis="0 -1 0" range="-145 145" armature="0.174"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.05" size="0.04" mass="1.44"/>
          <body name="right_upper_arm" pos="0 0 -0.05">
            <joint name="right_shoulder_yaw" class="arm" axis="0 0 1" range="-100 100" armature="0.068"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.22" size="0.035" mass="1.07"/>
            <body name="right_forearm" pos="0 0 -0.22">
              <joint name="right_elbow" class="arm" axis="0 -1 0" range="-77.5 77.5" armature="0.174"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.24" size="0.03" mass="0.55"/>
            </body>
          </body>
        </body>
      </body>

      <!-- Legs. Hip roll joints 0.182 m apart; hip pitch 0.118 m below the torso origin. -->
      <body name="left_hip_roll_link" pos="0 0.091 0">
        <joint name="left_hip_roll" axis="1 0 0" range="-60 60" armature="0.174"/>
        <geom type="cylinder" fromto="-0.05 0 0 0.05 0 0" size="0.045" mass="0.92"/>
        <body name="left_hip_yaw_link" pos="0 0 -0.05">
          <joint name="left_hip_yaw" axis="0 0 1" range="-40 40" armature="0.068"/>
          <geom type="cylinder" fromto="0 0 0 0 0 -0.05" size="0.04" mass="0.82"/>
          <body name="left_thigh" pos="0 0.009 -0.068">
            <joint name="left_hip_pitch" axis="0 -1 0" range="-60 90" armature="0.121"/>
            <!-- Hip-pitch and knee motors sit at the top of the thigh: its CoM is high. -->
            <inertial pos="0 0 -0.08" mass="7.7" diaginertia="0.12 0.12 0.02"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.45" size="0.05" mass="0"/>
            <body name="left_shin" pos="0 0 -0.45">
              <joint name="left_knee" axis="0 1 0" range="-5 133" armature="0.121"/>
              <inertial pos="0 0 -0.10" mass="2.9" diaginertia="0.045 0.045 0.004"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.45" size="0.035" mass="0"/>
              <body name="left_foot" pos="0 0 -0.45">
                <joint name="left_ankle_pitch" axis="0 -1 0" range="-30 48" armature="0.036"/>
                <joint name="left_ankle_roll" axis="1 0 0" range="-37 33" armature="0.036"/>
                <inertial pos="0.02 0 -0.035" mass="0.58" diaginertia="0.0012 0.0030 0.0035"/>
                <geom name="left_foot_box" class="collision" type="box" pos="0.02 0 -0.0385"
                      size="0.1175 0.04 0.0115" mass="0" rgba="0.25 0.5 0.85 1"/>
                <site name="left_foot_sole" pos="0 0 -0.05" size="0.01"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right_hip_roll_link" pos="0 -0.091 0">
        <joint name="right_hip_roll" axis="1 0 0" range="-60 60" armature="0.174"/>
        <geom type="cylinder" fromto="-0.05 0 0 0.05 0 0" size="0.045" mass="0.92"/>
        <body name="right_hip_yaw_link" pos="0 0 -0.05">
          <joint name="right_hip_yaw" axis="0 0 1" range="-40 40" armature="0.068"/>
          <geom type="cylinder" fromto="0 0 0 0 0 -0.05" size="0.04" mass="0.82"/>
          <body name="right_thigh" pos="0 -0.009 -0.068">
            <joint name="right_hip_pitch" axis="0 -1 0" range="-60 90" armature="0.121"/>
            <inertial pos="0 0 -0.08" mass="7.7" diaginertia="0.12 0.12 0.02"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.45" size="0.05" mass="0"/>
            <body name="right_shin" pos="0 0 -0.45">
              <joint name="right_knee" axis="0 1 0" range="-5 133" armature="0.121"/>
              <inertial pos="0 0 -0.10" mass="2.9" diaginertia="0.045 0.045 0.004"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.45" size="0.035" mass="0"/>
              <body name="right_foot" pos="0 0 -0.45">
                <joint name="right_ankle_pitch" axis="0 -1 0" range="-30 48" armature="0.036"/>
                <joint name="right_ankle_roll" axis="1 0 0" range="-33 37" armature="0.036"/>
                <inertial pos="0.02 0 -0.035" mass="0.58" diaginertia="0.0012 0.0030 0.0035"/>
                <geom name="right_foot_box" class="collision" type="box" pos="0.02 0 -0.0385"
                      size="0.1175 0.04 0.0115" mass="0" rgba="0.85 0.45 0.25 1"/>
                <site name="right_foot_sole" pos="0 0 -0.05" size="0.01"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Joint velocity limits (rad/s), Digit's motor limits; read by lipwalk's IK. -->
  <custom>
    <numeric name="velocity_limit:left_hip_roll" data="4.6"/>
    <numeric name="velocity_limit:left_hip_yaw" data="7.3"/>
    <numeric name="velocity_limit:left_hip_pitch" data="8.5"/>
    <numeric name="velocity_limit:left_knee" data="8.5"/>
    <numeric name="velocity_limit:left_ankle_pitch" data="11.5"/>
    <numeric name="velocity_limit:left_ankle_roll" data="11.5"/>
    <numeric name="velocity_limit:left_shoulder_roll" data="4.6"/>
    <numeric name="velocity_limit:left_shoulder_pitch" data="4.6"/>
    <numeric name="velocity_limit:left_shoulder_yaw" data="7.3"/>
    <numeric name="velocity_limit:left_elbow" data="4.6"/>
    <numeric name="velocity_limit:right_hip_roll" data="4.6"/>
    <numeric name="velocity_limit:right_hip_yaw" data="7.3"/>
    <numeric name="velocity_limit:right_hip_pitch" data="8.5"/>
    <numeric name="velocity_limit:right_knee" data="8.5"/>
    <numeric name="velocity_limit:right_ankle_pitch" data="11.5"/>
    <numeric name="velocity_limit:right_ankle_roll" data="11.5"/>
    <numeric name="velocity_limit:right_shoulder_roll" data="4.6"/>
    <numeric name="velocity_limit:right_shoulder_pitch" data="4.6"/>
    <numeric name="velocity_limit:right_shoulder_yaw" data="7.3"/>
    <numeric name="velocity_limit:right_elbow" data="4.6"/>
  </custom>

  <!-- The IMU's accelerometer (specific force, site frame = torso frame); its gyro is the free
       joint's body-frame rate and its orientation the torso's (src/sim/mujoco_robot.h). -->
  <sensor>
    <accelerometer name="torso_accelerometer" site="torso_imu"/>
  </sensor>

  <actuator>
    <motor name="left_hip_roll" joint="left_hip_roll" ctrlrange="-116.7 116.7"/>
    <motor name="left_hip_yaw" joint="left_hip_yaw" ctrlrange="-79 79"/>
    <motor name="left_hip_pitch" joint="left_hip_pitch" ctrlrange="-217 217"/>
    <motor name="left_knee" joint="left_knee" ctrlrange="-231 231"/>
    <motor name="left_ankle_pitch" joint="left_ankle_pitch" ctrlrange="-42 42"/>
    <motor name="left_ankle_roll" joint="left_ankle_roll" ctrlrange="-42 42"/>
    <motor name="right_hip_roll" joint="right_hip_roll" ctrlrange="-116.7 116.7"/>
    <motor name="right_hip_yaw" joint="right_hip_yaw" ctrlrange="-79 79"/>
    <motor name="right_hip_pitch" joint="right_hip_pitch" ctrlrange="-217 217"/>
    <motor name="right_knee" joint="right_knee" ctrlrange="-231 231"/>
    <motor name="right_ankle_pitch" joint="right_ankle_pitch" ctrlrange="-42 42"/>
    <motor name="right_ankle_roll" joint="right_ankle_roll" ctrlrange="-42 42"/>
    <motor name="left_shoulder_roll" joint="left_shoulder_roll" ctrlrange="-116.7 116.7"/>
    <motor name="left_shoulder_pitch" joint="left_shoulder_pitch" ctrlrange="-116.7 116.7"/>
    <motor name="left_shoulder_yaw" joint="left_shoulder_yaw" ctrlrange="-79 79"/>
    <motor name="left_elbow" joint="left_elbow" ctrlrange="-116.7 116.7"/>
    <motor name="right_shoulder_roll" joint="right_shoulder_roll" ctrlrange="-116.7 116.7"/>
    <motor name="right_shoulder_pitch" joint="right_shoulder_pitch" ctrlrange="-116.7 116.7"/>
    <motor name="right_shoulder_yaw" joint="right_shoulder_yaw" ctrlrange="-79 79"/>
    <motor name="right_elbow" joint="right_elbow" ctrlrange="-116.7 116.7"/>
  </actuator>
</mujoco>
