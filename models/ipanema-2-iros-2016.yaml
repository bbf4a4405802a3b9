# IPAnema 2 with CASPR's cable set 'IROS_CASPR_2016'.
#
# Transcribed from CASPR, data/model_config/models/SCDM/spatial_manipulators/IPAnema_2
# (the commits under provenance); the numbers are facts of the published model, this file is
# taut's. Its numbers are what
# `taut import caspr IPAnema_2_bodies.xml IPAnema_2_cables.xml --cable-set IROS_CASPR_2016` gives.
name: ipanema-2-iros-2016
description: >-
  IPAnema 2, 6 DOF, 8 cables, from CASPR (cable set IROS_CASPR_2016): ipanema-2 with the anchors of
  cables 0 and 2 moved to (-2, 3, 5) and (4, -1.5, 5) and the platform points of cables 0 and 1
  swapped; limits 0-200 N, mass 10 kg, centre of mass (0, 0, 0.5). Home pose (0, 0, 3).
source: >-
  As ipanema-2: A. Pott et al., 'IPAnema: A family of Cable-Driven Parallel Robots for Industrial
  Applications', 2013; this cable set as published with CASPR (D. Lau et al.,
  https://github.com/darwinlau/CASPR, model IPAnema_2; D. Lau et al., IROS 2016).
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
  max: 200.0
mass: 10.0
center_of_mass: [0.0, 0.0, 0.5]
inertia: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]  # kg·m², about the centre of mass: CASPR's <inertia ref="com">
gravity: [0.0, 0.0, -9.81]
home_pose:
  position: [0.0, 0.0, 3.0]
  orientation: [0.0, 0.0, 0.0]
provenance:
  project: CASPR
  url: https://github.com/darwinlau/CASPR
  files:
    - data/model_config/models/SCDM/spatial_manipulators/IPAnema_2/IPAnema_2_bodies.xml
    - data/model_config/models/SCDM/spatial_manipulators/IPAnema_2/IPAnema_2_cables.xml
  commits:
    - "9150ec92e2d810daa313cd6b519e072985fec3be"
    - "e01a8a9ded0b1ab065552c50b779acce75e45a9e"
  cable_set: IROS_CASPR_2016
  conventions: >-
    CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose holds
    the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced locations
    moved by com_location). Gravity 9.81 m/s² along -z.
