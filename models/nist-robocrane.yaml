# NIST RoboCrane, 6 DOF, 6 cables (r = 0), as published with CASPR: three anchors at 3 m,
# two cables each, to three platform points; per-cable limits.
#
# Transcribed from CASPR, data/model_config/models/SCDM/spatial_manipulators/NIST_ROBOCRANE
# (the commits under provenance); the numbers are facts of the published model, this file is
# taut's. Its numbers are what
# `taut import caspr NIST_RoboCrane_bodies.xml NIST_RoboCrane_cables.xml --cable-set original` gives.
name: nist-robocrane
description: >-
  NIST RoboCrane, 6 DOF, 6 cables (redundancy 0), from CASPR: three frame anchors 3.46 m from the
  axis at z = 3, each shared by two cables, to a triangle of three platform points; limits 0-1000 N
  for cables 0 and 2, 0-5000 N for the others; mass 1 kg as in CASPR. Home pose (0, 0, 1.5).
source: >-
  J. Albus, R. Bostelman and N. Dagalakis, 'The NIST RoboCrane', Journal of Robotic Systems 10(5),
  1993. Geometry, limits and mass as published with CASPR (D. Lau et al.,
  https://github.com/darwinlau/CASPR), model NIST_RoboCrane.
kind: spatial
frame_anchors:
  - [-3.0, -1.7321, 3.0]
  - [-3.0, -1.7321, 3.0]
  - [3.0, -1.7321, 3.0]
  - [3.0, -1.7321, 3.0]
  - [0.0, 3.4642, 3.0]
  - [0.0, 3.4642, 3.0]
platform_attachments:
  - [0.0, -0.866, 0.0]
  - [-0.75, 0.433, 0.0]
  - [0.0, -0.866, 0.0]
  - [0.75, 0.433, 0.0]
  - [-0.75, 0.433, 0.0]
  - [0.75, 0.433, 0.0]
tension_limits:
  min: 0.0
  max: [1000.0, 5000.0, 1000.0, 5000.0, 5000.0, 5000.0]
mass: 1.0
center_of_mass: [0.0, 0.0, 0.0]
inertia: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]  # kg·m², about the centre of mass: CASPR's <inertia ref="com">
gravity: [0.0, 0.0, -9.81]
home_pose:
  position: [0.0, 0.0, 1.5]
  orientation: [0.0, 0.0, 0.0]
provenance:
  project: CASPR
  url: https://github.com/darwinlau/CASPR
  files:
    - data/model_config/models/SCDM/spatial_manipulators/NIST_ROBOCRANE/NIST_RoboCrane_bodies.xml
    - data/model_config/models/SCDM/spatial_manipulators/NIST_ROBOCRANE/NIST_RoboCrane_cables.xml
  commits:
    - "5714d04e0f239d92b8b08f1560f8a101c7626c83"
    - "74fd70712cede6256197655e693b861945edaed4"
  cable_set: original
  conventions: >-
    CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose holds
    the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced locations
    moved by com_location). Gravity 9.81 m/s² along -z.
  notes: >-
    CASPR gives 1.0 kg with a unit inertia, which look like placeholders; transcribed as published.
    CASPR's bodies file at this commit has <links> as its root element.
