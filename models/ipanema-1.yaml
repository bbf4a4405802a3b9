# IPAnema 1 (Fraunhofer IPA), 6-DOF with 8 cables, as published with CASPR
# (data/model_config/models/SCDM/spatial_manipulators/IPAnema_1, cable set "original").
#
# Geometry
#   Frame: a 4 x 3 x 2 m box, x in [-2, 2], y in [-1.5, 1.5], z in [0, 2] (z up). Cables 0-3 leave
#   the top corners (z = 2), cables 4-7 the bottom corners (z = 0), both in the order
#   (-x, +y), (+x, +y), (+x, -y), (-x, -y).
#   Platform: a flat 0.12 x 0.12 m square in the platform's z = 0 plane; cable i and cable i + 4
#   share the platform point (+-0.06, +-0.06, 0) with the same signs as their frame corner
#   (straight pairing, as in CASPR).
#   Central pose: position (0, 0, 1), identity orientation (CASPR's initial pose).
#
# Limits 0 N to 720 N; mass 25 kg with its centre at the reference point (CASPR).
# Inertia 14 kg·m² about each axis (CASPR's bodies file; see provenance.notes: CASPR's value, not
#   a measured one — the IPAnema paper gives none).
name: ipanema-1
description: >-
  IPAnema 1 (Fraunhofer IPA), 6 DOF, 8 cables, from CASPR: frame a 4 x 3 x 2 m box (z in
  [0, 2]), cables 0-3 from the top corners and 4-7 from the bottom corners; platform a flat
  0.12 x 0.12 m square, cables i and i + 4 sharing a platform corner (straight pairing).
  Central pose (0, 0, 1).
source: >-
  A. Pott, H. Mütherich, W. Kraus, V. Schmidt, P. Miermeister and A. Verl, "IPAnema: A family of
  Cable-Driven Parallel Robots for Industrial Applications", in Cable-Driven Parallel Robots,
  Mechanisms and Machine Science vol. 12, Springer, 2013, pp. 119-134. Geometry, limits and mass
  as published with CASPR (D. Lau et al., https://github.com/darwinlau/CASPR), model IPAnema_1.
kind: spatial
frame_anchors:
  - [-2.0, 1.5, 2.0]
  - [2.0, 1.5, 2.0]
  - [2.0, -1.5, 2.0]
  - [-2.0, -1.5, 2.0]
  - [-2.0, 1.5, 0.0]
  - [2.0, 1.5, 0.0]
  - [2.0, -1.5, 0.0]
  - [-2.0, -1.5, 0.0]
platform_attachments:
  - [-0.06, 0.06, 0.0]
  - [0.06, 0.06, 0.0]
  - [0.06, -0.06, 0.0]
  - [-0.06, -0.06, 0.0]
  - [-0.06, 0.06, 0.0]
  - [0.06, 0.06, 0.0]
  - [0.06, -0.06, 0.0]
  - [-0.06, -0.06, 0.0]
tension_limits:
  min: 0.0
  max: 720.0
mass: 25.0
inertia: [[14.0, 0.0, 0.0], [0.0, 14.0, 0.0], [0.0, 0.0, 14.0]]  # kg·m², about the centre of mass: CASPR's (see the note)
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
  cable_set: original
  conventions: >-
    CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose holds
    the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced locations
    moved by com_location). Gravity 9.81 m/s² along -z.
  notes: >-
    Inertia 14 kg·m² about each axis through the centre of mass, no products: CASPR's <inertia ref="com"> for IPAnema_1 at the bodies commit above. The IPAnema paper gives no inertia; for 25 kg it is a radius of gyration of 0.75 m, large beside the 0.12 m platform: a value to reproduce CASPR's dynamics with, not a measured one.
