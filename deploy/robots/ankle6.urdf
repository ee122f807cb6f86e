<?xml version="1.0"?>
<!--
  ankle6: a planar humanoid with an ankle and other proportions than skeleton5, a serial chain
  foot - ankle - knee - hip - shoulder - elbow - hand in the x-z plane. Uniform rods but the
  foot; 19.8 kg in all, longer legs and a shorter trunk than skeleton5.

  Base frame: the foot is the floating base. Its origin is the heel, its +x runs along the sole
  to the toe (0.20 m), its +z up; the ankle sits 0.07 m above the sole, 0.05 m in front of the
  heel. At q = 0 it stands upright facing +x: the foot flat, legs straight, arms hanging.

  Every joint turns about -y (axis 0 -1 0): a positive angle is counter-clockwise seen with x
  right and z up.
    ankle   -35 .. 45 deg    positive tilts the shin back over the heel (plantar flexion),
                             negative forward over the toes (dorsiflexion)
    knee      0 .. 150 deg   flexion positive (thigh swings back over the shin), no
                             hyperextension
    hip    -140 ..  30 deg   flexion negative (trunk pitches forward), extension to 30
    shoulder -60 .. 180 deg  0 = arm hanging, 90 = forward, 180 = overhead
    elbow     0 .. 150 deg   flexion positive, 0 = straight
-->
<robot name="ankle6">
  <link name="foot">
    <inertial>
      <origin xyz="0.08 0 0.03"/>
      <mass value="0.8"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/>
    </inertial>
  </link>
  <link name="shin">
    <inertial>
      <origin xyz="0 0 0.15"/>
      <mass value="2.5"/>
      <!-- uniform rod: m l^2 / 12 -->
      <inertia ixx="0.01875" ixy="0" ixz="0" iyy="0.01875" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 0.15"/>
      <mass value="4.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.225"/>
      <mass value="10.0"/>
      <inertia ixx="0.16875" ixy="0" ixz="0" iyy="0.16875" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 -0.11"/>
      <mass value="1.5"/>
      <inertia ixx="0.00605" ixy="0" ixz="0" iyy="0.00605" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 -0.11"/>
      <mass value="1.0"/>
      <inertia ixx="0.0040333333" ixy="0" ixz="0" iyy="0.0040333333" iyz="0" izz="0.0"/>
    </inertial>
  </link>

  <joint name="ankle" type="revolute">
    <parent link="foot"/>
    <child link="shin"/>
    <origin xyz="0.05 0 0.07"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.6108652382" upper="0.7853981634" effort="60" velocity="10"/>
  </joint>
  <joint name="knee" type="revolute">
    <parent link="shin"/>
    <child link="thigh"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="2.6179938780" effort="100" velocity="10"/>
  </joint>
  <joint name="hip" type="revolute">
    <parent link="thigh"/>
    <child link="torso"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.4434609528" upper="0.5235987756" effort="100" velocity="10"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="torso"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.45"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.0471975512" upper="3.1415926536" effort="60" velocity="10"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 -0.22"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="2.6179938780" effort="40" velocity="10"/>
  </joint>
</robot>
