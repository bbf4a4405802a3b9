<?xml version="1.0" encoding="utf-8"?>
<bodies_system>
  <links>
    <link_rigid num="1" name="The_Cable_Robot_Simulator">
      <joint type="SPATIAL_EULER_XYZ" q_initial="5.9 7.5 4.3 0 0 0"/>
      <physical>
        <mass>100</mass>
        <com_location>0.0 0.0 0.0</com_location>
        <inertia ref="com">
          <Ixx>10.0</Ixx>
          <Iyy>10.0</Iyy>
          <Izz>10.0</Izz>
          <Ixy>0.0</Ixy>
          <Ixz>0.0</Ixz>
          <Iyz>0.0</Iyz>
        </inertia>
      </physical>
    </link_rigid>
  </links>
</bodies_system>
