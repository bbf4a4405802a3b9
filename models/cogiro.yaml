# CoGiRo (LIRMM / Tecnalia), a large suspended robot, 6 DOF, 8 cables, as published with CASPR.
#
# Transcribed from CASPR, data/model_config/models/SCDM/spatial_manipulators/CoGiRo
# (the commits under provenance); the numbers are facts of the published model, this file is
# taut's. Its numbers are what
# `taut import caspr CoGiRo_bodies.xml CoGiRo_cables.xml --cable-set original` gives.
name: cogiro
description: >-
  CoGiRo, 6 DOF, 8 cables, from CASPR: a suspended robot, frame anchors in pairs at the corners of
  a 15 x 11 m rectangle about 5.4 m up; platform points at heights 0 and 1 m (crossed cables).
  Limits 100-5000 N, mass 91.058 kg, centre of mass (-0.034, -0.013, 0.264). Home pose (0, 0, 2).
source: >-
  M. Gouttefarde, J.-F. Collard, N. Riehl and C. Baradat, 'Geometry Selection of a Redundantly
  Actuated Cable-Suspended Parallel Robot', IEEE Transactions on Robotics 31(2), 2015. Geometry,
  limits and mass as published with CASPR (D. Lau et al., https://github.com/darwinlau/CASPR),
  model CoGiRo.
kind: spatial
frame_anchors:
  - [-7.1775, -5.4361, 5.3911]
  - [-7.4594, -5.1504, 5.3999]
  - [-7.3911, 5.194, 5.3976]
  - [-7.1026, 5.4753, 5.4094]
  - [7.2398, 5.3759, 5.4093]
  - [7.5208, 5.0851, 5.42]
  - [7.4461, -5.2539, 5.3874]
  - [7.1608, -5.5342, 5.3973]
platform_attachments:
  - [0.5032, -0.4928, 0.0]
  - [-0.5097, 0.3508, 0.9976]
  - [-0.5032, -0.27, 0.0]
  - [0.496, 0.3561, 0.9996]
  - [-0.5032, 0.4928, 0.0]
  - [0.4998, -0.3404, 0.9991]
  - [0.5021, 0.275, -0.0007]
  - [-0.5045, -0.3463, 0.9976]
tension_limits:
  min: 100.0
  max: 5000.0
mass: 91.058
center_of_mass: [-0.034, -0.013, 0.264]
inertia: [[36.598, -0.453, 3.012], [-0.453, 35.982, -1.539], [3.012, -1.539, 25.439]]  # kg·m², about the centre of mass: CASPR's <inertia ref="com">
gravity: [0.0, 0.0, -9.81]
home_pose:
  position: [0.0, 0.0, 2.0]
  orientation: [0.0, 0.0, 0.0]
provenance:
  project: CASPR
  url: https://github.com/darwinlau/CASPR
  files:
    - data/model_config/models/SCDM/spatial_manipulators/CoGiRo/CoGiRo_bodies.xml
    - data/model_config/models/SCDM/spatial_manipulators/CoGiRo/CoGiRo_cables.xml
  commits:
    - "3e94bae9ae5bc23c9489afd499168f79381d01cc"
    - "48462242e83624ec0db315c198e1bdce4fe33f2e"
  cable_set: original
  conventions: >-
    CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose holds
    the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced locations
    moved by com_location). Gravity 9.81 m/s² along -z.
