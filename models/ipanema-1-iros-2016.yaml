# IPAnema 1 with CASPR's cable set 'IROS_CASPR_2016' (the set of CASPR's IROS 2016 paper):
# anchors and platform points unlike 'ipanema-1'; cable 5 (index 5) limited to 200 N.
#
# Transcribed from CASPR, data/model_config/models/SCDM/spatial_manipulators/IPAnema_1
# (the commits under provenance); the numbers are facts of the published model, this file is
# taut's. Its numbers are what
# `taut import caspr IPAnema_1_bodies.xml IPAnema_1_cables.xml --cable-set IROS_CASPR_2016` gives.
name: ipanema-1-iros-2016
description: >-
  IPAnema 1, 6 DOF, 8 cables, from CASPR (cable set IROS_CASPR_2016): the frame and platform of
  ipanema-2-iros-2016 (anchors at z = 5 and 1, platform points (+-0.65, +-0.125, 0.25) / (+-0.75,
  +-0.10, 0.75) m); limits 0-720 N except cable index 5 (0-200 N). Mass 25 kg. Home pose (0, 0, 1).
source: >-
  As ipanema-1: A. Pott et al., 'IPAnema: A family of Cable-Driven Parallel Robots for Industrial
  Applications', 2013; this cable set as published with CASPR (D. Lau et al.,
  https://github.com/darwinlau/CASPR, model IPAnema_1; D. Lau et al., IROS 2016).
kind: spatial
frame_anchors:
  - [-2.0, 3.0, 5.0]
  - [4.0, 3.0, 5.0]
  - [4.0, -1.5, 5.0]
  - [-4.0, -3.0, 5.0]
  - [-4.0, 3.0, 1.0]
  - [4.0, 3.0, 1.0]
  - [4.0, -3.0, 1.0]
  - [-4.0, -3.0, 1.0]
platform_attachments:
  - [0.65, 0.125, 0.25]
  - [-0.65, 0.125, 0.25]
  - [0.65, -0.125, 0.25]
  - [-0.65, -0.125, 0.25]
  - [-0.75, 0.1, 0.75]
  - [0.75, 0.1, 0.75]
  - [0.75, -0.1, 0.75]
  - [-0.75, -0.1, 0.75]
tension_limits:
  min: 0.0
  max: [720.0, 720.0, 720.0, 720.0, 720.0, 200.0, 720.0, 720.0]
mass: 25.0
center_of_mass: [0.0, 0.0, 0.0]
inertia: [[14.0, 0.0, 0.0], [0.0, 14.0, 0.0], [0.0, 0.0, 14.0]]  # kg·m², about the centre of mass: CASPR's (see the note)
gravity: [0.0, 0.0, -9.81]
home_pose:
  position: [0.0, 0.0, 1.0]
  orientation: [0.0, 0.0, 0.0]
provenance:
  project: CASPR
  url: https://github.com/darwinlau/CASPR
  files:
    - data/model_config/models/SCDM/spatial_manipulators/IPAnema_1/IPAnema_1_bodies.xml
    - data/model_config/models/SCDM/spatial_manipulators/IPAnema_1/IPAnema_1_cables.xml
  commits:
    - "0db1b8b7fd9be9a2526cb92e307cfdafebc0945f"
    - "16386930a0f95802e950482addfd6d6f95cd78d5"
  cable_set: IROS_CASPR_2016
  conventions: >-
    CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose holds
    the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced locations
    moved by com_location). Gravity 9.81 m/s² along -z.
  notes: >-
    Inertia 14 kg·m² about each axis through the centre of mass, no products: CASPR's <inertia ref="com"> for IPAnema_1 at the bodies commit above. The IPAnema paper gives no inertia; for 25 kg it is a radius of gyration of 0.75 m, large beside the 0.12 m platform: a value to reproduce CASPR's dynamics with, not a measured one.
    Per-cable limits as published: cable 6 of CASPR (index 5 here) has force_max 200.
