# CAROCA with its swivelling pulleys (CASPR cable set 'with_rotating_pulleys'): each cable
# enters a 0.045 m pulley at the anchor of 'caroca', travelling along +z.
#
# Transcribed from CASPR, data/model_config/models/SCDM/spatial_manipulators/CAROCA
# (the commits under provenance); the numbers are facts of the published model, this file is
# taut's. Its numbers are what
# `taut import caspr CAROCA_bodies.xml CAROCA_cables.xml --cable-set with_rotating_pulleys` gives.
name: caroca-pulleys
description: >-
  CAROCA, 6 DOF, 8 cables, from CASPR (cable set with_rotating_pulleys): the frame anchors of
  caroca are where each cable enters a swivelling pulley of radius 0.045 m, along +z; platform,
  limits and mass as caroca. Home pose (0, 0, 1).
source: >-
  Tecnalia / LIRMM CAROCA reconfigurable cable robot (J.-B. Izard et al.). Geometry, pulleys,
  limits and mass as published with CASPR (D. Lau et al., https://github.com/darwinlau/CASPR),
  model CAROCA.
kind: spatial
frame_anchors:
  - [1.659, -2.85, 3.221]
  - [1.35, -3.159, 3.221]
  - [-1.35, -3.159, 3.221]
  - [-1.659, -2.85, 3.221]
  - [-1.659, 2.85, 3.221]
  - [-1.35, 3.159, 3.221]
  - [1.359, 3.159, 3.221]
  - [1.659, 2.85, 3.221]
platform_attachments:
  - [0.16, 0.14, 0.105]
  - [-0.13, -0.21, -0.105]
  - [0.13, -0.21, 0.105]
  - [-0.16, 0.14, -0.105]
  - [-0.16, -0.14, 0.105]
  - [0.13, 0.21, -0.105]
  - [-0.13, 0.21, 0.105]
  - [0.16, -0.14, -0.105]
pulleys:
  - {radius: 0.045, axis: [0.0, 0.0, 1.0]}
  - {radius: 0.045, axis: [0.0, 0.0, 1.0]}
  - {radius: 0.045, axis: [0.0, 0.0, 1.0]}
  - {radius: 0.045, axis: [0.0, 0.0, 1.0]}
  - {radius: 0.045, axis: [0.0, 0.0, 1.0]}
  - {radius: 0.045, axis: [0.0, 0.0, 1.0]}
  - {radius: 0.045, axis: [0.0, 0.0, 1.0]}
  - {radius: 0.045, axis: [0.0, 0.0, 1.0]}
tension_limits:
  min: 0.0
  max: 1000.0
mass: 150.0
center_of_mass: [0.0, 0.0, 0.0]
inertia: [[6.5, 0.0, 0.0], [0.0, 20.0, 0.0], [0.0, 0.0, 22.5]]  # kg·m², about the centre of mass: CASPR's <inertia ref="com">
gravity: [0.0, 0.0, -9.81]
home_pose:
  position: [0.0, 0.0, 1.0]
  orientation: [0.0, 0.0, 0.0]
provenance:
  project: CASPR
  url: https://github.com/darwinlau/CASPR
  files:
    - data/model_config/models/SCDM/spatial_manipulators/CAROCA/CAROCA_bodies.xml
    - data/model_config/models/SCDM/spatial_manipulators/CAROCA/CAROCA_cables.xml
  commits:
    - "16386930a0f95802e950482addfd6d6f95cd78d5"
    - "16386930a0f95802e950482addfd6d6f95cd78d5"
  cable_set: with_rotating_pulleys
  conventions: >-
    CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose holds
    the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced locations
    moved by com_location). Gravity 9.81 m/s² along -z.
  notes: >-
    As caroca: the active 150 kg platform of CASPR's bodies file; the anchor x = 1.359 of CASPR's
    cable 7 (index 6) transcribed as published.
