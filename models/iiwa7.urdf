<?xml version="1.0"?>
<!--
  KUKA LBR iiwa 7 R800, 7 revolute joints with alternating axes, written from the offsets
  between consecutive axis crossings in KUKA's data sheet (LBR iiwa 7 R800, "Specification"),
  as gathered in tvsolve's shared reference notes (not re-checked against the sheet itself):
    base-shoulder 0.340 m, shoulder-elbow 0.400 m, elbow-wrist 0.400 m, wrist-flange 0.126 m.
  At q = 0 the arm stands straight up; the joint frames are placed at the axis crossings
  (A1 at the base, A2 and A3 at the shoulder, A4 and A5 at the elbow, A6 and A7 at the
  wrist); tool0 is the flange. The axis directions z, y, z, -y, z, y, z are this file's
  choice (the usual one of ROS descriptions): check them against your controller's signs.
  Joint limits (degrees, the reference notes): +-170, +-120, +-170, +-120, +-170, +-120, +-175.
  Velocities (deg/s) 98, 98, 100, 130, 140, 180, 180 and torques (Nm) 176, 176, 110, 110, 110,
  40, 40 are the figures commonly quoted for the R800, likewise not re-checked against the sheet.
-->
<robot name="iiwa7">
  <link name="base_link"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <link name="link5"/>
  <link name="link6"/>
  <link name="link7"/>
  <link name="tool0"/>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.710422666954443" effort="176"/>
  </joint>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.34" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="1.710422666954443" effort="176"/>
  </joint>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.7453292519943295" effort="110"/>
  </joint>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="2.2689280275926285" effort="110"/>
  </joint>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="2.443460952792061" effort="110"/>
  </joint>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="3.141592653589793" effort="40"/>
  </joint>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900767" upper="3.0543261909900767" velocity="3.141592653589793" effort="40"/>
  </joint>
  <joint name="tool0_fixed" type="fixed">
    <parent link="link7"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.126" rpy="0 0 0"/>
  </joint>
</robot>
