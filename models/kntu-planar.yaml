# KNTU planar robot (K. N. Toosi University of Technology), 3 DOF, 4 cables (r = 1), as
# published with CASPR. CASPR's gravity is perpendicular to its plane: gravity [0, 0].
#
# Transcribed from CASPR, data/model_config/models/SCDM/planar_manipulators/KNTU_planar
# (the commits under provenance); the numbers are facts of the published model, this file is
# taut's. Its numbers are what
# `taut import caspr KNTU_planar_bodies.xml KNTU_planar_cables.xml --cable-set original` gives.
name: kntu-planar
description: >-
  KNTU planar, 3 DOF (x, y, theta), 4 cables, from CASPR: anchors at (+-1.12, +-1.05) m, two cables
  on each end of a 0.3 m bar; limits 0.001-60 N, mass 5 kg, moving in a horizontal plane (no
  gravity in the plane). Home pose (0, 0), theta 0.
source: >-
  KNTU planar cable robot (H. D. Taghirad et al., K. N. Toosi University of Technology). Geometry,
  limits and mass as published with CASPR (D. Lau et al., https://github.com/darwinlau/CASPR),
  model KNTU_planar.
kind: planar
frame_anchors:
  - [-1.12, -1.05]
  - [-1.12, 1.05]
  - [1.12, -1.05]
  - [1.12, 1.05]
platform_attachments:
  - [-0.15, 0.0]
  - [-0.15, 0.0]
  - [0.15, 0.0]
  - [0.15, 0.0]
tension_limits:
  min: 0.001
  max: 60.0
mass: 5.0
center_of_mass: [0.0, 0.0]
inertia: 0.1  # kg·m², Izz about the centre of mass: CASPR's <inertia ref="com">
gravity: [0.0, 0.0]
home_pose:
  position: [0.0, 0.0]
  orientation: 0.0
provenance:
  project: CASPR
  url: https://github.com/darwinlau/CASPR
  files:
    - data/model_config/models/SCDM/planar_manipulators/KNTU_planar/KNTU_planar_bodies.xml
    - data/model_config/models/SCDM/planar_manipulators/KNTU_planar/KNTU_planar_cables.xml
  commits:
    - "0db1b8b7fd9be9a2526cb92e307cfdafebc0945f"
    - "16386930a0f95802e950482addfd6d6f95cd78d5"
  cable_set: original
  conventions: >-
    CASPR joint PLANAR_XY, q = [x y theta], R = Rz(theta). Platform points relative to the joint
    (com-referenced locations moved by com_location). CASPR's gravity (-z) is perpendicular to the
    plane of motion: gravity [0, 0].
