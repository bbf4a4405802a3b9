# SEGESTA (Universität Duisburg-Essen), 6 DOF, 10 cables (r = 4), as published with CASPR.
#
# Transcribed from CASPR, data/model_config/models/SCDM/spatial_manipulators/SEGESTA
# (the commits under provenance); the numbers are facts of the published model, this file is
# taut's. Its numbers are what
# `taut import caspr SEGESTA_bodies.xml SEGESTA_cables.xml --cable-set original` gives.
name: segesta
description: >-
  SEGESTA, 6 DOF, 10 cables (redundancy 4), from CASPR: a 1.5 x 1.4 x 1 m frame, a small platform
  (about 0.08 x 0.09 x 0.07 m); limits 0-5000 N, mass 0.125 kg. Home pose (0, 0, 0.5).
source: >-
  M. Hiller, S. Fang, S. Mielczarek, R. Verhoeven and D. Franitza, 'Design, analysis and
  realization of tendon-based parallel manipulators', Mechanism and Machine Theory 40(4), 2005.
  Geometry, limits and mass as published with CASPR (D. Lau et al.,
  https://github.com/darwinlau/CASPR), model SEGESTA.
kind: spatial
frame_anchors:
  - [0.74, -0.679, 0.0]
  - [-0.734, -0.6425, 0.0975]
  - [0.74, -0.679, 1.007]
  - [-0.74, -0.679, 1.007]
  - [0.734, 0.6425, 0.0975]
  - [-0.74, 0.679, 0.0]
  - [0.74, 0.679, 1.007]
  - [-0.74, 0.679, 1.007]
  - [-0.009, -0.632, 0.811]
  - [0.009, 0.632, 0.811]
platform_attachments:
  - [0.04, 0.0, 0.035]
  - [-0.04, 0.0, 0.035]
  - [0.0375, -0.0375, -0.035]
  - [-0.0375, -0.0375, -0.035]
  - [0.04, 0.0, 0.035]
  - [-0.04, 0.0, 0.035]
  - [0.0375, 0.0375, -0.035]
  - [-0.0375, 0.0375, -0.035]
  - [0.0, -0.045, 0.0385]
  - [0.0, 0.045, 0.0385]
tension_limits:
  min: 0.0
  max: 5000.0
mass: 0.125
center_of_mass: [0.0, 0.0, 0.0]
inertia: [[0.0003, 0.0, 0.0], [0.0, 0.0003, 0.0], [0.0, 0.0, 0.0003]]  # kg·m², about the centre of mass: CASPR's <inertia ref="com">
gravity: [0.0, 0.0, -9.81]
home_pose:
  position: [0.0, 0.0, 0.5]
  orientation: [0.0, 0.0, 0.0]
provenance:
  project: CASPR
  url: https://github.com/darwinlau/CASPR
  files:
    - data/model_config/models/SCDM/spatial_manipulators/SEGESTA/SEGESTA_bodies.xml
    - data/model_config/models/SCDM/spatial_manipulators/SEGESTA/SEGESTA_cables.xml
  commits:
    - "16386930a0f95802e950482addfd6d6f95cd78d5"
    - "16386930a0f95802e950482addfd6d6f95cd78d5"
  cable_set: original
  conventions: >-
    CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose holds
    the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced locations
    moved by com_location). Gravity 9.81 m/s² along -z.
