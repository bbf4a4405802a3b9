# The Cable Robot Simulator (Max Planck Institute for Biological Cybernetics), 6 DOF, 8 cables,
# as published with CASPR.
#
# Transcribed from CASPR, data/model_config/models/SCDM/spatial_manipulators/The_Cable_Robot_Simulator
# (the commits under provenance); the numbers are facts of the published model, this file is
# taut's. Its numbers are what
# `taut import caspr The_Cable_Robot_Simulator_bodies.xml The_Cable_Robot_Simulator_cables.xml --cable-set original` gives.
name: cable-robot-simulator
description: >-
  The Cable Robot Simulator (MPI for Biological Cybernetics), 6 DOF, 8 cables, from CASPR: a
  hall-sized frame (about 11 x 15 x 8 m), anchors high and low at four corners; a 3 x 2.5 x 1.4 m
  platform; limits 1000-14000 N, mass 100 kg. Home pose (5.9, 7.5, 4.3).
source: >-
  P. Miermeister, M. Lächele, R. Boss, C. Masone, C. Schenk, J. Tesch, M. Kerger, H. Teufel, A.
  Pott and H. H. Bülthoff, 'The CableRobot Simulator: Large Scale Motion Platform Based on Cable
  Robot Technology', IROS 2016. Geometry, limits and mass as published with CASPR (D. Lau et al.,
  https://github.com/darwinlau/CASPR), model The_Cable_Robot_Simulator.
kind: spatial
frame_anchors:
  - [0.8, 14.9, 7.9]
  - [0.8, 14.9, 0.6]
  - [11.3, 14.6, 7.9]
  - [11.3, 14.6, 1.2]
  - [11.2, 0.6, 7.9]
  - [11.2, 0.5, 1.2]
  - [0.42, 0.5, 8.0]
  - [0.42, 0.5, 0.7]
platform_attachments:
  - [-1.4, 0.5, -0.7]
  - [-0.8, 1.2, 0.7]
  - [1.5, 0.4, -0.7]
  - [1.0, 1.1, 0.7]
  - [0.8, -1.3, -0.7]
  - [1.4, -0.6, 0.7]
  - [-0.9, -1.2, -0.7]
  - [-1.4, -0.4, 0.7]
tension_limits:
  min: 1000.0
  max: 14000.0
mass: 100.0
center_of_mass: [0.0, 0.0, 0.0]
inertia: [[10.0, 0.0, 0.0], [0.0, 10.0, 0.0], [0.0, 0.0, 10.0]]  # kg·m², about the centre of mass: CASPR's <inertia ref="com">
gravity: [0.0, 0.0, -9.81]
home_pose:
  position: [5.9, 7.5, 4.3]
  orientation: [0.0, 0.0, 0.0]
provenance:
  project: CASPR
  url: https://github.com/darwinlau/CASPR
  files:
    - data/model_config/models/SCDM/spatial_manipulators/The_Cable_Robot_Simulator/The_Cable_Robot_Simulator_bodies.xml
    - data/model_config/models/SCDM/spatial_manipulators/The_Cable_Robot_Simulator/The_Cable_Robot_Simulator_cables.xml
  commits:
    - "7631e682c7ca8bb7b46bffed06452572988c3ee7"
    - "16386930a0f95802e950482addfd6d6f95cd78d5"
  cable_set: original
  conventions: >-
    CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose holds
    the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced locations
    moved by com_location). Gravity 9.81 m/s² along -z.
