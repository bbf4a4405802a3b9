# FAST, the feed cabin of the Five-hundred-meter Aperture Spherical radio Telescope, 6 DOF,
# 6 cables (r = 0), as published with CASPR.
#
# Transcribed from CASPR, data/model_config/models/SCDM/spatial_manipulators/FAST
# (the commits under provenance); the numbers are facts of the published model, this file is
# taut's. Its numbers are what
# `taut import caspr FAST_bodies.xml FAST_cables.xml --cable-set original` gives.
name: fast
description: >-
  FAST feed cabin, 6 DOF, 6 cables (redundancy 0: the tensions are unique where they exist), from
  CASPR: six towers 300 m from the centre, 270 m high; cables in pairs to three platform points 6.5
  m from its centre; limits 120-1200 kN, mass 30091.8 kg. Home pose (0, 0, 100).
source: >-
  Five-hundred-meter Aperture Spherical radio Telescope (FAST), National Astronomical Observatories
  of China; feed-support cable robot. Geometry, limits and mass as published with CASPR (D. Lau et
  al., https://github.com/darwinlau/CASPR), model FAST.
kind: spatial
frame_anchors:
  - [259.8076, 150.0, 270.0]
  - [0.0, 300.0, 270.0]
  - [-259.8076, 150.0, 270.0]
  - [-259.8076, -150.0, 270.0]
  - [0.0, -300.0, 270.0]
  - [259.8076, -150.0, 270.0]
platform_attachments:
  - [3.25, 5.6292, 0.0]
  - [3.25, 5.6292, 0.0]
  - [-6.5, 0.0, 0.0]
  - [-6.5, 0.0, 0.0]
  - [3.25, -5.6292, 0.0]
  - [3.25, -5.6292, 0.0]
tension_limits:
  min: 120000.0
  max: 1200000.0
mass: 30091.8
center_of_mass: [0.0, 0.0, 0.0]
inertia: [[10000.0, 0.0, 0.0], [0.0, 10000.0, 0.0], [0.0, 0.0, 10000.0]]  # kg·m², about the centre of mass: CASPR's <inertia ref="com">
gravity: [0.0, 0.0, -9.81]
home_pose:
  position: [0.0, 0.0, 100.0]
  orientation: [0.0, 0.0, 0.0]
provenance:
  project: CASPR
  url: https://github.com/darwinlau/CASPR
  files:
    - data/model_config/models/SCDM/spatial_manipulators/FAST/FAST_bodies.xml
    - data/model_config/models/SCDM/spatial_manipulators/FAST/FAST_cables.xml
  commits:
    - "2c0a5797525ba35d34ad045361d425167e8b96c3"
    - "74fd70712cede6256197655e693b861945edaed4"
  cable_set: original
  conventions: >-
    CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose holds
    the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced locations
    moved by com_location). Gravity 9.81 m/s² along -z.
