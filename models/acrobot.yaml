# ACROBOT (IRT Jules Verne), a small suspended robot, 6 DOF, 8 cables, as published with CASPR.
#
# Transcribed from CASPR, data/model_config/models/SCDM/spatial_manipulators/ACROBOT
# (the commits under provenance); the numbers are facts of the published model, this file is
# taut's. Its numbers are what
# `taut import caspr ACROBOT_bodies.xml ACROBOT_cables.xml --cable-set original` gives.
name: acrobot
description: >-
  ACROBOT, 6 DOF, 8 cables, from CASPR: all anchors at z = 1.165 m near the corners of a 1.05 m
  square (suspended); platform points within a 0.33 x 0.35 x 0.14 m box, off-centre; limits 0-80 N;
  mass 1 kg and centre of mass (0.1645, 0.177, 0.149) as in CASPR. Home pose (0.5, 0.5, 0.5).
source: >-
  ACROBOT, IRT Jules Verne (Nantes). Geometry, limits and mass as published with CASPR (D. Lau et
  al., https://github.com/darwinlau/CASPR), model ACROBOT.
kind: spatial
frame_anchors:
  - [0.095, 0.04, 1.165]
  - [0.045, 0.1, 1.165]
  - [0.045, 1.04, 1.165]
  - [0.095, 1.095, 1.165]
  - [1.035, 1.095, 1.165]
  - [1.085, 1.04, 1.165]
  - [1.09, 0.095, 1.165]
  - [1.035, 0.045, 1.165]
platform_attachments:
  - [0.306, 0.0, 0.137]
  - [0.0, 0.327, 0.013]
  - [0.0, 0.025, 0.137]
  - [0.302, 0.354, 0.011]
  - [0.013, 0.354, 0.138]
  - [0.329, 0.025, 0.012]
  - [0.328, 0.332, 0.137]
  - [0.028, 0.0, 0.012]
tension_limits:
  min: 0.0
  max: 80.0
mass: 1.0
center_of_mass: [0.1645, 0.177, 0.149]
inertia: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]  # kg·m², about the centre of mass: CASPR's <inertia ref="com">
gravity: [0.0, 0.0, -9.81]
home_pose:
  position: [0.5, 0.5, 0.5]
  orientation: [0.0, 0.0, 0.0]
provenance:
  project: CASPR
  url: https://github.com/darwinlau/CASPR
  files:
    - data/model_config/models/SCDM/spatial_manipulators/ACROBOT/ACROBOT_bodies.xml
    - data/model_config/models/SCDM/spatial_manipulators/ACROBOT/ACROBOT_cables.xml
  commits:
    - "2c0a5797525ba35d34ad045361d425167e8b96c3"
    - "16386930a0f95802e950482addfd6d6f95cd78d5"
  cable_set: original
  conventions: >-
    CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose holds
    the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced locations
    moved by com_location). Gravity 9.81 m/s² along -z.
  notes: >-
    CASPR gives 1.0 kg with a unit inertia, which look like placeholders; transcribed as published.
