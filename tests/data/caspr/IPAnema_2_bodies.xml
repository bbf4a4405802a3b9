<?xml version="1.0" encoding="utf-8"?>
<bodies_system>
  <links>
    <link_rigid num="1" name="IPAnema_2">
      <joint type="SPATIAL_EULER_XYZ" q_initial="0 0 3.0 0 0 0"/>
      <physical>
        <mass>10.0</mass>
        <com_location>0.0 0.0 0.5</com_location>
        <inertia ref="com">
          <Ixx>1.0</Ixx>
          <Iyy>1.0</Iyy>
          <Izz>1.0</Izz>
          <Ixy>0.0</Ixy>
          <Ixz>0.0</Ixz>
          <Iyz>0.0</Iyz>
        </inertia>
      </physical>
    </link_rigid>
  </links>
</bodies_system>
