<?xml version="1.0" encoding="utf-8"?>
<bodies_system>
  <links>
    <link_rigid num="1" name="KNTU_planar">
      <joint type="PLANAR_XY" q_initial="0 0 0"/>
      <physical>
        <mass>5</mass>
        <com_location>0.0 0.0 0.0</com_location>
        <inertia ref="com">
          <Ixx>0.0</Ixx>
          <Iyy>0.0</Iyy>
          <Izz>0.1</Izz>
          <Ixy>0.0</Ixy>
          <Ixz>0.0</Ixz>
          <Iyz>0.0</Iyz>
        </inertia>
      </physical>
    </link_rigid>
  </links>
</bodies_system>
