<!--
  Agility Digit v3, written for lipwalk from the public model's facts
  (/work/shared/notes/digit-v3-model-facts.md; see docs/digit_v3.md): every body's frame, mass,
  CoM and full inertia, every joint's axis, range, stiffness, damping, armature and friction, the
  six connect closures, the motors' gears and limits are the public model's numbers. The geometry
  is ours and primitive only: capsules along the links, a capsule per rod (orange), a capsule per
  heel spring (green), the public model's foot boxes.

  Frames: every joint sits at its body origin and turns about the body z axis (hip pitch and
  shoulder pitch about -z). The right side is the left side mirrored in the x-z plane, so a
  mirrored pose has q_right = -q_left. qpos order: base (7), left leg (23), left arm (4),
  right leg (23), right arm (4); actuators in the low-level API's motor order (left leg, right
  leg, left arm, right arm); ctrl is the motor-side torque (joint torque = gear x ctrl).

  Collision: only the foot boxes collide (contype 2 / conaffinity 1, the floor 1 / 2), so the
  robot touches the floor but never itself: the feet cannot catch each other.
-->
<mujoco model="digit_v3">
  <compiler angle="degree" eulerseq="xyz" autolimits="true"/>
  <option timestep="0.0005" solver="Newton" iterations="50" gravity="0 0 -9.80665"/>

  <default>
    <joint limited="true" solreflimit="0.001 1"/>
    <geom contype="0" conaffinity="0" condim="1" solref="0.005 1" group="1"/>
    <equality solref="0.001 1.1" solimp="0.9 0.95 0.001 0.1 2"/>
    <motor ctrllimited="true"/>
    <default class="visual">
      <geom rgba="0.45 0.47 0.52 1" mass="0"/>
    </default>
    <default class="rod">
      <geom rgba="0.95 0.55 0.15 1" mass="0"/>
    </default>
    <default class="spring">
      <geom rgba="0.25 0.8 0.3 1" mass="0"/>
    </default>
    <default class="foot">
      <geom contype="2" conaffinity="1" condim="3" friction="0.7 0.01 0.005" group="0"
            rgba="0.85 0.45 0.25 1" mass="0"/>
    </default>
  </default>

  <worldbody>
    <body name="torso/base" pos="0 0 1.0">
      <freejoint name="base"/>
      <inertial pos="0.001636612541 0.0002001180789 0.2593064529" mass="15.028392"
                fullinertia="0.3759052548 0.3441935 0.09873232746 -8.776732849e-05 0.008498611229 6.621611757e-05"/>
      <geom class="visual" name="torso-base" type="box" pos="0.008 0 0.21" size="0.0975 0.087 0.245"
            rgba="0.35 0.38 0.45 1"/>
      <geom class="visual" type="cylinder" pos="0.02 0 0.49" size="0.05 0.0325"/>
      <!-- IMU frame: x = torso up, y = torso left, z = torso backward (the public model's). -->
      <site name="torso/base/imu" pos="0 0 0" euler="0 -90 0" size="0.01"/>
      <!-- The torso frame (x forward, y left, z up): the torso orientation task's frame (ours). -->
      <site name="torso/base/frame" pos="0 0 0" size="0.005"/>
      <body name="left-leg/hip-roll" pos="-0.001 0.091 0" quat="0.694697 0.131892 -0.694697 -0.131892">
        <inertial pos="-0.001967 0.000244 0.031435" mass="0.915088" fullinertia="0.001017 0.001148 0.000766 -3e-06 1.3e-05 -4e-06"/>
        <joint name="left-leg/hip-roll" type="hinge" axis="0 0 1" range="-60 60" damping="1" armature="0.173823936" frictionloss="1"/>
        <geom class="visual" type="capsule" fromto="0 0 0 -0.0505 0 0.044" size="0.03"/>
        <body name="left-leg/hip-yaw" pos="-0.0505 0 0.044" quat="0.707107 0 -0.707107 0">
          <inertial pos="1e-05 -0.001945 0.042033" mass="0.818753" fullinertia="0.001627 0.001929 0.00077 -1e-06 2e-06 5.3e-05"/>
          <joint name="left-leg/hip-yaw" type="hinge" axis="0 0 1" range="-40 40" damping="1" armature="0.067899975" frictionloss="1"/>
          <geom class="visual" type="capsule" fromto="0 0 0 0 0.004 0.068" size="0.035"/>
          <body name="left-leg/hip-pitch" pos="0 0.004 0.068" quat="0.270598 0.270598 -0.653281 0.653281">
            <inertial pos="0.060537 0.000521 -0.038857" mass="6.244279" fullinertia="0.011533 0.033345 0.033958 -0.000171 0.000148 0.000178"/>
            <joint name="left-leg/hip-pitch" type="hinge" axis="0 0 -1" range="-60 90" damping="1" armature="0.1204731904" frictionloss="0.5"/>
            <geom class="visual" type="capsule" fromto="0 0 -0.04 0.12 0 -0.04" size="0.05"/>
            <geom class="visual" type="box" pos="0.06 0 -0.04" size="0.06 0.05 0.05"/>
            <body name="left-leg/achilles-rod" pos="0 0 0.046" quat="0.752692 0.026589 0.023803 -0.657405">
              <inertial pos="0.2506 0 0" mass="0.178148" fullinertia="3e-06 0.004501 0.004501 0 0 0"/>
              <joint name="left-leg/achilles-rod" type="ball" limited="false" damping="0.01"/>
              <geom class="rod" name="left-leg/achilles-rod" type="capsule" fromto="0 0 0 0.501194 -0.000012 -0.000005" size="0.007"/>
            </body>
            <body name="left-leg/knee" pos="0.12 0 0.0045" quat="0.707107 0 0 -0.707107">
              <inertial pos="0.045641 0.042154 0.001657" mass="1.227077" fullinertia="0.002643 0.005098 0.007019 -0.001832 6.6e-05 4.5e-05"/>
              <joint name="left-leg/knee" type="hinge" axis="0 0 1" range="-80 58.4" damping="1" armature="0.1204731904" frictionloss="0.5"/>
              <geom class="visual" type="capsule" fromto="0 0 0 0.060677 0.047406 0" size="0.03"/>
              <body name="left-leg/shin" pos="0.060677 0.047406 0" quat="1 0 0 0">
                <inertial pos="0.174265 0.010265 0.00107" mass="0.895793" fullinertia="0.001128 0.022492 0.022793 0.001098 0.000196 -3e-06"/>
                <joint name="left-leg/shin" type="hinge" axis="0 0 1" limited="false" stiffness="6000" damping="0"/>
                <geom class="visual" type="capsule" fromto="0 0 0 0.434759 0.02 0" size="0.03"/>
                <body name="left-leg/tarsus" pos="0.434759 0.02 0" quat="0.622515 0 0 0.782608">
                  <inertial pos="0.100777 -0.029183 0.000678" mass="1.322865" fullinertia="0.000932 0.016409 0.016501 0.00061 0.000102 9e-06"/>
                  <joint name="left-leg/tarsus" type="hinge" axis="0 0 1" range="-50.3 71.6" damping="0.1"/>
                  <geom class="visual" type="capsule" fromto="0 0 0 0.408 -0.04 0" size="0.02"/>
                  <body name="left-leg/heel-spring" pos="-0.01766 -0.029456 0.00104" quat="0.209352 0.010903 -0.037547 0.977058">
                    <inertial pos="0.049086 0.004739 -4.5e-05" mass="0.230018" fullinertia="5.5e-05 0.00074 0.000701 1.5e-05 1e-06 0"/>
                    <joint name="left-leg/heel-spring" type="hinge" axis="0 0 1" range="-6 6" stiffness="4375" damping="0"/>
                    <geom class="spring" name="left-leg/heel-spring" type="capsule" fromto="0 0 0 0.113789 -0.011056 0" size="0.008"/>
                  </body>
                  <body name="left-leg/toe-a" pos="0.059 -0.034 -0.0276" quat="0 0.713495 -0.700660 0">
                    <inertial pos="0.005161 1e-06 -0.002248" mass="0.139557" fullinertia="2.9e-05 5.8e-05 7.4e-05 0 -4e-06 0"/>
                    <joint name="left-leg/toe-a" type="hinge" axis="0 0 1" range="-46.2755 44.9815" damping="1" armature="0.036089475" frictionloss="1"/>
                    <geom class="visual" type="capsule" fromto="0 0 0 0.057 0 -0.008" size="0.01"/>
                    <body name="left-leg/toe-a-rod" pos="0.057 0 -0.008" quat="0.716517 -0.010899 0.015451 -0.697313">
                      <inertial pos="0.171071 0 0" mass="0.090983" fullinertia="1e-06 0.001182 0.001182 0 0 0"/>
                      <joint name="left-leg/toe-a-rod" type="ball" limited="false" damping="0.01"/>
                      <geom class="rod" name="left-leg/toe-a-rod" type="capsule" fromto="0 0 0 0.340095 0.000394 0.000676" size="0.006"/>
                    </body>
                  </body>
                  <body name="left-leg/toe-b" pos="0.111 -0.034 0.0276" quat="0.713495 0 0 -0.700660">
                    <inertial pos="0.005161 1e-06 -0.002248" mass="0.139557" fullinertia="2.9e-05 5.8e-05 7.4e-05 0 -4e-06 0"/>
                    <joint name="left-leg/toe-b" type="hinge" axis="0 0 1" range="-45.8918 45.5476" damping="1" armature="0.036089475" frictionloss="1"/>
                    <geom class="visual" type="capsule" fromto="0 0 0 0.057 0 -0.008" size="0.01"/>
                    <body name="left-leg/toe-b-rod" pos="0.057 0 -0.008" quat="0.716979 -0.020103 -0.017939 0.696574">
                      <inertial pos="0.142991 0 0" mass="0.079507" fullinertia="1e-06 0.000768 0.000768 0 0 0"/>
                      <joint name="left-leg/toe-b-rod" type="ball" limited="false" damping="0.01"/>
                      <geom class="rod" name="left-leg/toe-b-rod" type="capsule" fromto="0 0 0 0.288097 -0.000289 -0.000859" size="0.006"/>
                    </body>
                  </body>
                  <body name="left-leg/toe-pitch" pos="0.408 -0.04 0" quat="0.810297 0 0 0.586019">
                    <inertial pos="-0.000141 2e-06 3e-06" mass="0.043881" fullinertia="5e-06 8e-06 4e-06 0 0 0"/>
                    <joint name="left-leg/toe-pitch" type="hinge" axis="0 0 1" range="-44 34" damping="0.1"/>
                    <geom class="visual" type="sphere" size="0.015"/>
                    <body name="left-leg/toe-roll" pos="0 0 0" quat="0.707107 0 0.707107 0">
                      <inertial pos="9e-06 -0.028084 -0.023204" mass="0.531283" fullinertia="0.00187 0.001616 0.000843 0 0 0.000566"/>
                      <joint name="left-leg/toe-roll" type="hinge" axis="0 0 1" range="-37 33" damping="0.1"/>
                      <geom class="foot" name="left-foot" type="box" size="0.04 0.1175 0.0115" pos="0 -0.0437 -0.0255" euler="-60 0 0"/>
                      <site name="left-foot-mid" pos="0 -0.065 -0.02" euler="120 180 90" size="0.01"/>
                      <site name="left-foot-sole" pos="0 -0.0536593 -0.03125" euler="120 180 90" size="0.008" rgba="1 0.2 0.2 1"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="left-arm/shoulder-roll" pos="-0.001 0.12 0.4" quat="0.704416 -0.061628 -0.704416 0.061628">
        <inertial pos="-0.000819 -0.003158 0.023405" mass="0.535396" fullinertia="0.000704 0.00075 0.000298 1.4e-05 1.2e-05 3.5e-05"/>
        <joint name="left-arm/shoulder-roll" type="hinge" axis="0 0 1" range="-75 75" damping="2" armature="0.173823936" frictionloss="2"/>
        <geom class="visual" type="capsule" fromto="0 0 0 -0.00317 -0.011055 0.0555" size="0.03"/>
        <body name="left-arm/shoulder-pitch" pos="-0.00317 -0.011055 0.0555" quat="0.609264 0.684584 0.177045 -0.358884">
          <inertial pos="-4.2e-05 -0.061882 -0.073788" mass="1.440357" fullinertia="0.006761 0.002087 0.005778 -6e-06 -3e-06 -0.002046"/>
          <joint name="left-arm/shoulder-pitch" type="hinge" axis="0 0 -1" range="-145 145" damping="2" armature="0.173823936" frictionloss="2"/>
          <geom class="visual" type="capsule" fromto="0 0 0 0 -0.165 -0.1" size="0.038"/>
          <body name="left-arm/shoulder-yaw" pos="0 -0.165 -0.1" quat="0.707107 0.707107 0 0">
            <inertial pos="-3e-05 0.001937 0.11407" mass="1.065387" fullinertia="0.006967 0.007003 0.000673 -1e-06 -1e-06 -1.5e-05"/>
            <joint name="left-arm/shoulder-yaw" type="hinge" axis="0 0 1" range="-100 100" damping="2" armature="0.067899975" frictionloss="2"/>
            <geom class="visual" type="capsule" fromto="0 0 0 0 -0.0385 0.185" size="0.035"/>
            <body name="left-arm/elbow" pos="0 -0.0385 0.185" quat="0.693520 0.693520 -0.137950 0.137950">
              <inertial pos="0.107996 0.000521 -0.017765" mass="0.550582" fullinertia="0.000476 0.009564 0.009437 -2.9e-05 0.001403 9e-06"/>
              <joint name="left-arm/elbow" type="hinge" axis="0 0 1" range="-77.5 77.5" damping="2" armature="0.173823936" frictionloss="2"/>
              <geom class="visual" type="capsule" fromto="0 0 0 0.35 0 -0.05" size="0.025"/>
              <geom class="visual" type="sphere" pos="0.37937 0 -0.061912" size="0.015"/>
            </body>
          </body>
        </body>
      </body>
      <body name="right-leg/hip-roll" pos="-0.001 -0.091 0" quat="0.694697 -0.131892 -0.694697 0.131892">
        <inertial pos="-0.001967 -0.000244 0.031435" mass="0.915088" fullinertia="0.001017 0.001148 0.000766 3e-06 1.3e-05 4e-06"/>
        <joint name="right-leg/hip-roll" type="hinge" axis="0 0 1" range="-60 60" damping="1" armature="0.173823936" frictionloss="1"/>
        <geom class="visual" type="capsule" fromto="0 0 0 -0.0505 0 0.044" size="0.03"/>
        <body name="right-leg/hip-yaw" pos="-0.0505 0 0.044" quat="0.707107 0 -0.707107 0">
          <inertial pos="1e-05 0.001945 0.042033" mass="0.818753" fullinertia="0.001627 0.001929 0.00077 1e-06 2e-06 -5.3e-05"/>
          <joint name="right-leg/hip-yaw" type="hinge" axis="0 0 1" range="-40 40" damping="1" armature="0.067899975" frictionloss="1"/>
          <geom class="visual" type="capsule" fromto="0 0 0 0 -0.004 0.068" size="0.035"/>
          <body name="right-leg/hip-pitch" pos="0 -0.004 0.068" quat="0.270598 -0.270598 -0.653281 -0.653281">
            <inertial pos="0.060537 -0.000521 -0.038857" mass="6.244279" fullinertia="0.011533 0.033345 0.033958 0.000171 0.000148 -0.000178"/>
            <joint name="right-leg/hip-pitch" type="hinge" axis="0 0 -1" range="-90 60" damping="1" armature="0.1204731904" frictionloss="0.5"/>
            <geom class="visual" type="capsule" fromto="0 0 -0.04 0.12 0 -0.04" size="0.05"/>
            <geom class="visual" type="box" pos="0.06 0 -0.04" size="0.06 0.05 0.05"/>
            <body name="right-leg/achilles-rod" pos="0 0 0.046" quat="0.752692 -0.026589 0.023803 0.657405">
              <inertial pos="0.2506 0 0" mass="0.178148" fullinertia="3e-06 0.004501 0.004501 0 0 0"/>
              <joint name="right-leg/achilles-rod" type="ball" limited="false" damping="0.01"/>
              <geom class="rod" name="right-leg/achilles-rod" type="capsule" fromto="0 0 0 0.501194 1.2e-05 -5e-06" size="0.007"/>
            </body>
            <body name="right-leg/knee" pos="0.12 0 0.0045" quat="0.707107 0 0 0.707107">
              <inertial pos="0.045641 -0.042154 0.001657" mass="1.227077" fullinertia="0.002643 0.005098 0.007019 0.001832 6.6e-05 -4.5e-05"/>
              <joint name="right-leg/knee" type="hinge" axis="0 0 1" range="-58.4 80" damping="1" armature="0.1204731904" frictionloss="0.5"/>
              <geom class="visual" type="capsule" fromto="0 0 0 0.060677 -0.047406 0" size="0.03"/>
              <body name="right-leg/shin" pos="0.060677 -0.047406 0" quat="1 0 0 0">
                <inertial pos="0.174265 -0.010265 0.00107" mass="0.895793" fullinertia="0.001128 0.022492 0.022793 -0.001098 0.000196 3e-06"/>
                <joint name="right-leg/shin" type="hinge" axis="0 0 1" limited="false" stiffness="6000" damping="0"/>
                <geom class="visual" type="capsule" fromto="0 0 0 0.434759 -0.02 0" size="0.03"/>
                <body name="right-leg/tarsus" pos="0.434759 -0.02 0" quat="0.622515 0 0 -0.782608">
                  <inertial pos="0.100777 0.029183 0.000678" mass="1.322865" fullinertia="0.000932 0.016409 0.016501 -0.00061 0.000102 -9e-06"/>
                  <joint name="right-leg/tarsus" type="hinge" axis="0 0 1" range="-71.6 50.3" damping="0.1"/>
                  <geom class="visual" type="capsule" fromto="0 0 0 0.408 0.04 0" size="0.02"/>
                  <body name="right-leg/heel-spring" pos="-0.01766 0.029456 0.00104" quat="0.209352 -0.010903 -0.037547 -0.977058">
                    <inertial pos="0.049086 -0.004739 -4.5e-05" mass="0.230018" fullinertia="5.5e-05 0.00074 0.000701 -1.5e-05 1e-06 0"/>
                    <joint name="right-leg/heel-spring" type="hinge" axis="0 0 1" range="-6 6" stiffness="4375" damping="0"/>
                    <geom class="spring" name="right-leg/heel-spring" type="capsule" fromto="0 0 0 0.113789 0.011056 0" size="0.008"/>
                  </body>
                  <body name="right-leg/toe-a" pos="0.059 0.034 -0.0276" quat="0 -0.713495 -0.70066 0">
                    <inertial pos="0.005161 -1e-06 -0.002248" mass="0.139557" fullinertia="2.9e-05 5.8e-05 7.4e-05 0 -4e-06 0"/>
                    <joint name="right-leg/toe-a" type="hinge" axis="0 0 1" range="-44.9815 46.2755" damping="1" armature="0.036089475" frictionloss="1"/>
                    <geom class="visual" type="capsule" fromto="0 0 0 0.057 0 -0.008" size="0.01"/>
                    <body name="right-leg/toe-a-rod" pos="0.057 0 -0.008" quat="0.716517 0.010899 0.015451 0.697313">
                      <inertial pos="0.171071 0 0" mass="0.090983" fullinertia="1e-06 0.001182 0.001182 0 0 0"/>
                      <joint name="right-leg/toe-a-rod" type="ball" limited="false" damping="0.01"/>
                      <geom class="rod" name="right-leg/toe-a-rod" type="capsule" fromto="0 0 0 0.340095 -0.000394 0.000676" size="0.006"/>
                    </body>
                  </body>
                  <body name="right-leg/toe-b" pos="0.111 0.034 0.0276" quat="0.713495 0 0 0.70066">
                    <inertial pos="0.005161 -1e-06 -0.002248" mass="0.139557" fullinertia="2.9e-05 5.8e-05 7.4e-05 0 -4e-06 0"/>
                    <joint name="right-leg/toe-b" type="hinge" axis="0 0 1" range="-45.5476 45.8918" damping="1" armature="0.036089475" frictionloss="1"/>
                    <geom class="visual" type="capsule" fromto="0 0 0 0.057 0 -0.008" size="0.01"/>
                    <body name="right-leg/toe-b-rod" pos="0.057 0 -0.008" quat="0.716979 0.020103 -0.017939 -0.696574">
                      <inertial pos="0.142991 0 0" mass="0.079507" fullinertia="1e-06 0.000768 0.000768 0 0 0"/>
                      <joint name="right-leg/toe-b-rod" type="ball" limited="false" damping="0.01"/>
                      <geom class="rod" name="right-leg/toe-b-rod" type="capsule" fromto="0 0 0 0.288097 0.000289 -0.000859" size="0.006"/>
                    </body>
                  </body>
                  <body name="right-leg/toe-pitch" pos="0.408 0.04 0" quat="0.810297 0 0 -0.586019">
                    <inertial pos="-0.000141 -2e-06 3e-06" mass="0.043881" fullinertia="5e-06 8e-06 4e-06 0 0 0"/>
                    <joint name="right-leg/toe-pitch" type="hinge" axis="0 0 1" range="-34 44" damping="0.1"/>
                    <geom class="visual" type="sphere" size="0.015"/>
                    <body name="right-leg/toe-roll" pos="0 0 0" quat="0.707107 0 0.707107 0">
                      <inertial pos="9e-06 0.028084 -0.023204" mass="0.531283" fullinertia="0.00187 0.001616 0.000843 0 0 -0.000566"/>
                      <joint name="right-leg/toe-roll" type="hinge" axis="0 0 1" range="-33 37" damping="0.1"/>
                      <geom class="foot" name="right-foot" type="box" size="0.04 0.1175 0.0115" pos="0 0.0437 -0.0255" euler="60 0 0"/>
                      <site name="right-foot-mid" pos="0 0.065 -0.02" euler="60 0 90" size="0.01"/>
                      <site name="right-foot-sole" pos="0 0.0536593 -0.03125" euler="60 0 90" size="0.008" rgba="1 0.2 0.2 1"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right-arm/shoulder-roll" pos="-0.001 -0.12 0.4" quat="0.704416 0.061628 -0.704416 -0.061628">
        <inertial pos="-0.000819 0.003158 0.023405" mass="0.535396" fullinertia="0.000704 0.00075 0.000298 -1.4e-05 1.2e-05 -3.5e-05"/>
        <joint name="right-arm/shoulder-roll" type="hinge" axis="0 0 1" range="-75 75" damping="2" armature="0.173823936" frictionloss="2"/>
        <geom class="visual" type="capsule" fromto="0 0 0 -0.00317 0.011055 0.0555" size="0.03"/>
        <body name="right-arm/shoulder-pitch" pos="-0.00317 0.011055 0.0555" quat="0.609264 -0.684584 0.177045 0.358884">
          <inertial pos="-4.2e-05 0.061882 -0.073788" mass="1.440357" fullinertia="0.006761 0.002087 0.005778 6e-06 -3e-06 0.002046"/>
          <joint name="right-arm/shoulder-pitch" type="hinge" axis="0 0 -1" range="-145 145" damping="2" armature="0.173823936" frictionloss="2"/>
          <geom class="visual" type="capsule" fromto="0 0 0 0 0.165 -0.1" size="0.038"/>
          <body name="right-arm/shoulder-yaw" pos="0 0.165 -0.1" quat="0.707107 -0.707107 0 0">
            <inertial pos="-3e-05 -0.001937 0.11407" mass="1.065387" fullinertia="0.006967 0.007003 0.000673 1e-06 -1e-06 1.5e-05"/>
            <joint name="right-arm/shoulder-yaw" type="hinge" axis="0 0 1" range="-100 100" damping="2" armature="0.067899975" frictionloss="2"/>
            <geom class="visual" type="capsule" fromto="0 0 0 0 0.0385 0.185" size="0.035"/>
            <body name="right-arm/elbow" pos="0 0.0385 0.185" quat="0.69352 -0.69352 -0.13795 -0.13795">
              <inertial pos="0.107996 -0.000521 -0.017765" mass="0.550582" fullinertia="0.000476 0.009564 0.009437 2.9e-05 0.001403 -9e-06"/>
              <joint name="right-arm/elbow" type="hinge" axis="0 0 1" range="-77.5 77.5" damping="2" armature="0.173823936" frictionloss="2"/>
              <geom class="visual" type="capsule" fromto="0 0 0 0.35 0 -0.05" size="0.025"/>
              <geom class="visual" type="sphere" pos="0.37937 0 -0.061912" size="0.015"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- The closed chains: MuJoCo puts body2's point where body1's anchor is at qpos0 (all-zero
       pose, which is loop-consistent), so the rod lengths come from the frames. -->
  <equality>
    <connect name="left-leg/achilles-rod" body1="left-leg/heel-spring" body2="left-leg/achilles-rod" anchor="0.113789 -0.011056 0"/>
    <connect name="left-leg/toe-a-rod" body1="left-leg/toe-roll" body2="left-leg/toe-a-rod" anchor="0.0179 -0.009551 -0.054164"/>
    <connect name="left-leg/toe-b-rod" body1="left-leg/toe-roll" body2="left-leg/toe-b-rod" anchor="-0.0181 -0.009551 -0.054164"/>
    <connect name="right-leg/achilles-rod" body1="right-leg/heel-spring" body2="right-leg/achilles-rod" anchor="0.113789 0.011056 0"/>
    <connect name="right-leg/toe-a-rod" body1="right-leg/toe-roll" body2="right-leg/toe-a-rod" anchor="0.0179 0.009551 -0.054164"/>
    <connect name="right-leg/toe-b-rod" body1="right-leg/toe-roll" body2="right-leg/toe-b-rod" anchor="-0.0181 0.009551 -0.054164"/>
  </equality>

  <!-- Joint-side no-load speeds (rad/s) = motor no-load rpm (actuator user) x 2 pi / 60 / gear. -->
  <custom>
    <numeric name="velocity_limit:left-leg/hip-roll" data="4.581489"/>
    <numeric name="velocity_limit:left-leg/hip-yaw" data="7.330383"/>
    <numeric name="velocity_limit:left-leg/hip-pitch" data="8.508480"/>
    <numeric name="velocity_limit:left-leg/knee" data="8.508480"/>
    <numeric name="velocity_limit:left-leg/toe-a" data="11.519173"/>
    <numeric name="velocity_limit:left-leg/toe-b" data="11.519173"/>
    <numeric name="velocity_limit:right-leg/hip-roll" data="4.581489"/>
    <numeric name="velocity_limit:right-leg/hip-yaw" data="7.330383"/>
    <numeric name="velocity_limit:right-leg/hip-pitch" data="8.508480"/>
    <numeric name="velocity_limit:right-leg/knee" data="8.508480"/>
    <numeric name="velocity_limit:right-leg/toe-a" data="11.519173"/>
    <numeric name="velocity_limit:right-leg/toe-b" data="11.519173"/>
    <numeric name="velocity_limit:left-arm/shoulder-roll" data="4.581489"/>
    <numeric name="velocity_limit:left-arm/shoulder-pitch" data="4.581489"/>
    <numeric name="velocity_limit:left-arm/shoulder-yaw" data="7.330383"/>
    <numeric name="velocity_limit:left-arm/elbow" data="4.581489"/>
    <numeric name="velocity_limit:right-arm/shoulder-roll" data="4.581489"/>
    <numeric name="velocity_limit:right-arm/shoulder-pitch" data="4.581489"/>
    <numeric name="velocity_limit:right-arm/shoulder-yaw" data="7.330383"/>
    <numeric name="velocity_limit:right-arm/elbow" data="4.581489"/>
  </custom>

  <!-- Low-level API motor order. ctrlrange is the motor-side torque (N m); user = no-load rpm. -->
  <actuator>
    <motor name="left-leg/hip-roll" joint="left-leg/hip-roll" gear="80" ctrlrange="-1.4125 1.4125" user="3500"/>
    <motor name="left-leg/hip-yaw" joint="left-leg/hip-yaw" gear="50" ctrlrange="-1.5835307242068533 1.5835307242068533" user="3500"/>
    <motor name="left-leg/hip-pitch" joint="left-leg/hip-pitch" gear="16" ctrlrange="-13.557993638726353 13.557993638726353" user="1300"/>
    <motor name="left-leg/knee" joint="left-leg/knee" gear="16" ctrlrange="-14.457309387714753 14.457309387714753" user="1300"/>
    <motor name="left-leg/toe-a" joint="left-leg/toe-a" gear="50" ctrlrange="-0.8395188473154137 0.8395188473154137" user="5500"/>
    <motor name="left-leg/toe-b" joint="left-leg/toe-b" gear="50" ctrlrange="-0.8395188473154137 0.8395188473154137" user="5500"/>
    <motor name="right-leg/hip-roll" joint="right-leg/hip-roll" gear="80" ctrlrange="-1.4125 1.4125" user="3500"/>
    <motor name="right-leg/hip-yaw" joint="right-leg/hip-yaw" gear="50" ctrlrange="-1.5835307242068533 1.5835307242068533" user="3500"/>
    <motor name="right-leg/hip-pitch" joint="right-leg/hip-pitch" gear="16" ctrlrange="-13.557993638726353 13.557993638726353" user="1300"/>
    <motor name="right-leg/knee" joint="right-leg/knee" gear="16" ctrlrange="-14.457309387714753 14.457309387714753" user="1300"/>
    <motor name="right-leg/toe-a" joint="right-leg/toe-a" gear="50" ctrlrange="-0.8395188473154137 0.8395188473154137" user="5500"/>
    <motor name="right-leg/toe-b" joint="right-leg/toe-b" gear="50" ctrlrange="-0.8395188473154137 0.8395188473154137" user="5500"/>
    <motor name="left-arm/shoulder-roll" joint="left-arm/shoulder-roll" gear="80" ctrlrange="-1.4125 1.4125" user="3500"/>
    <motor name="left-arm/shoulder-pitch" joint="left-arm/shoulder-pitch" gear="80" ctrlrange="-1.4125 1.4125" user="3500"/>
    <motor name="left-arm/shoulder-yaw" joint="left-arm/shoulder-yaw" gear="50" ctrlrange="-1.5835307242068533 1.5835307242068533" user="3500"/>
    <motor name="left-arm/elbow" joint="left-arm/elbow" gear="80" ctrlrange="-1.4125 1.4125" user="3500"/>
    <motor name="right-arm/shoulder-roll" joint="right-arm/shoulder-roll" gear="80" ctrlrange="-1.4125 1.4125" user="3500"/>
    <motor name="right-arm/shoulder-pitch" joint="right-arm/shoulder-pitch" gear="80" ctrlrange="-1.4125 1.4125" user="3500"/>
    <motor name="right-arm/shoulder-yaw" joint="right-arm/shoulder-yaw" gear="50" ctrlrange="-1.5835307242068533 1.5835307242068533" user="3500"/>
    <motor name="right-arm/elbow" joint="right-arm/elbow" gear="80" ctrlrange="-1.4125 1.4125" user="3500"/>
  </actuator>

  <sensor>
    <gyro name="torso/base/imu-gyro" site="torso/base/imu" cutoff="34.9" noise="0.00173"/>
    <accelerometer name="torso/base/imu-accel" site="torso/base/imu" cutoff="157" noise="0.0396"/>
    <magnetometer name="torso/base/imu-mag" site="torso/base/imu" cutoff="2.5" noise="0.001"/>
    <framequat name="torso/base/imu-quat" objtype="site" objname="torso/base/imu"/>
  </sensor>
</mujoco>
