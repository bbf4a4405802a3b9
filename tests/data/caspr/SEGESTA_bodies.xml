<?xml version="1.0" encoding="utf-8"?>
<bodies_system>
  <links>
    <link_rigid num="1" name="SEGESTA">
      <joint type="SPATIAL_EULER_XYZ" q_initial="0 0 0.5 0 0 0"/>
      <physical>
        <mass>0.125</mass>
        <com_location>0.0 0.0 0.0</com_location>
        <inertia ref="com">
          <Ixx>0.0003</Ixx>
          <Iyy>0.0003</Iyy>
          <Izz>0.0003</Izz>
          <Ixy>0.0</Ixy>
          <Ixz>0.0</Ixz>
          <Iyz>0.0</Iyz>
        </inertia>
      </physical>
    </link_rigid>
  </links>
</bodies_system>
