<?xml version="1.0"?>
<!--
  skeleton5-deep-knee: skeleton5 (see skeleton5.urdf for frames, signs and masses) with the knee
  folding to 170 degrees instead of 150: heel to buttock, kneeling sitting back on the heels.
  Everything else is the same.

  Why it ships: with skeleton5's human-like ranges no quasi-static way up from supine exists in
  the plane (README, "Supine"): sitting keeps the centre of mass behind the heel, and the pose that
  would bring it over the feet needs the knee past 150 or the hip folded past 140. Widened one at
  a time on step-0.05 maps, the knee to 170 or the hip to 178 lets the map plan supine to
  standing; the knee to 165 or 168, or the hip to 170, does not. Kneeling on folded knees is
  nearer to a person than a torso folded flat onto the legs, so the supine experiments run on
  this robot.

  Ranges, in skeleton5's sign:
    knee      0 .. 170 deg
    hip    -140 ..  30 deg
    shoulder -60 .. 180 deg
    elbow     0 .. 150 deg
-->
<robot name="skeleton5-deep-knee">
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
    <limit lower="0.0" upper="2.9670597284" effort="100" velocity="10"/>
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
