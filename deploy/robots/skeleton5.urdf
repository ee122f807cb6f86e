<?xml version="1.0"?>
<!--
  skeleton5: the thesis's 5-link symmetric skeleton (link ratio 1:1:2:1:1), a planar serial chain
  foot - knee - hip - shoulder - elbow - hand in the x-z plane. Uniform rods; 100 Nm per joint.

  Base frame: the shin is the floating base. Its origin is the foot point (the heel), its +z runs
  up the shin to the knee, its +x points forward to the toe. A rigid massless sole of 0.12 m
  runs from the heel (0, 0) to the toe (0.12, 0) at right angles to the shin (it is part of the
  shin; see skeleton5.contacts.json). At q = 0 the robot stands upright facing +x with straight
  legs and the arms hanging down.

  Every joint turns about -y (axis 0 -1 0), so a positive angle is counter-clockwise seen with x
  right and z up. Human-like limits, in that sign:
    knee      0 .. 150 deg   flexion positive (thigh swings back over the shin); 0 = straight,
                             no hyperextension (the knee cap of thesis 2.4.3)
    hip    -140 ..  30 deg   flexion negative (torso pitches forward over the thigh),
                             extension to 30 deg
    shoulder -60 .. 180 deg  flexion positive (0 = arm hanging, 90 = forward, 180 = overhead),
                             extension to 60 deg
    elbow     0 .. 150 deg   flexion positive; 0 = straight, no hyperextension
-->
<robot name="skeleton5">
  <link name="shin">
    <inertial>
      <origin xyz="0 0 0.125"/>
      <mass value="2.0"/>
      <!-- uniform rod: m l^2 / 12 about the centre, about x and y -->
      <inertia ixx="0.0104166667" ixy="0" ixz="0" iyy="0.0104166667" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 0.125"/>
      <mass value="3.0"/>
      <inertia ixx="0.015625" ixy="0" ixz="0" iyy="0.015625" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.25"/>
      <mass value="8.0"/>
      <inertia ixx="0.1666666667" ixy="0" ixz="0" iyy="0.1666666667" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 -0.125"/>
      <mass value="1.5"/>
      <inertia ixx="0.0078125" ixy="0" ixz="0" iyy="0.0078125" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 -0.125"/>
      <mass value="1.0"/>
      <inertia ixx="0.0052083333" ixy="0" ixz="0" iyy="0.0052083333" iyz="0" izz="0.0"/>
    </inertial>
  </link>

  <joint name="knee" type="revolute">
    <parent link="shin"/>
    <child link="thigh"/>
    <origin xyz="0 0 0.25"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="2.6179938780" effort="100" velocity="10"/>
  </joint>
  <joint name="hip" type="revolute">
    <parent link="thigh"/>
    <child link="torso"/>
    <origin xyz="0 0 0.25"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.4434609528" upper="0.5235987756" effort="100" velocity="10"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="torso"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.5"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.0471975512" upper="3.1415926536" effort="100" velocity="10"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 -0.25"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="2.6179938780" effort="100" velocity="10"/>
  </joint>
</robot>
