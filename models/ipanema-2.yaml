# IPAnema 2 (Fraunhofer IPA), 6-DOF with 8 cables, as published with CASPR
# (data/model_config/models/SCDM/spatial_manipulators/IPAnema_2, cable set "original").
#
# Geometry
#   Frame: an 8 x 6 m footprint, x in [-4, 4], y in [-3, 3]; cables 0-3 leave the upper corners
#   (z = 5), cables 4-7 the lower corners (z = 1), both in the order (-x, +y), (+x, +y),
#   (+x, -y), (-x, -y): the (-+4, +-3) pattern read as (-4, 3), (4, 3), (4, -3), (-4, -3).
#   Platform: the upper cables attach low on the platform, at (x, y, z) = (-+0.65, +-0.125, 0.25),
#   the lower cables high, at (-+0.75, +-0.10, 0.75), each with the same x, y signs as its frame
#   corner: cable i's frame point pairs with platform point i. Upper and lower cables therefore
#   cross over the height of the platform, as on the real robot.
#   Central pose: position (0, 0, 3), identity orientation (CASPR's initial pose; the middle of
#   the anchors' height).
#
# Limits 0 N to 200 N; mass 10 kg with its centre at (0, 0, 0.5) in the platform frame (CASPR).
name: ipanema-2
description: >-
  IPAnema 2 (Fraunhofer IPA), 6 DOF, 8 cables, from CASPR: frame anchors at (-+4, +-3, 5)
  (cables 0-3) and (-+4, +-3, 1) (cables 4-7) in the order (-4, 3), (4, 3), (4, -3), (-4, -3);
  platform points (-+0.65, +-0.125, 0.25) for the upper cables and (-+0.75, +-0.10, 0.75) for
  the lower ones, same signs as their anchors. Centre of mass (0, 0, 0.5). Central pose (0, 0, 3).
source: >-
  A. Pott, H. Mütherich, W. Kraus, V. Schmidt, P. Miermeister and A. Verl, "IPAnema: A family of
  Cable-Driven Parallel Robots for Industrial Applications", in Cable-Driven Parallel Robots,
  Mechanisms and Machine Science vol. 12, Springer, 2013, pp. 119-134. Geometry, limits, mass and
  centre of mass as published with CASPR (D. Lau et al., https://github.com/darwinlau/CASPR),
  model IPAnema_2.
kind: spatial
frame_anchors:
  - [-4.0, 3.0, 5.0]
  - [4.0, 3.0, 5.0]
  - [4.0, -3.0, 5.0]
  - [-4.0, -3.0, 5.0]
  - [-4.0, 3.0, 1.0]
  - [4.0, 3.0, 1.0]
  - [4.0, -3.0, 1.0]
  - [-4.0, -3.0, 1.0]
platform_attachments:
  - [-0.65, 0.125, 0.25]
  - [0.65, 0.125, 0.25]
  - [0.65, -0.125, 0.25]
  - [-0.65, -0.125, 0.25]
  - [-0.75, 0.10, 0.75]
  - [0.75, 0.10, 0.75]
  - [0.75, -0.10, 0.75]
  - [-0.75, -0.10, 0.75]
tension_limits:
  min: 0.0
  max: 200.0
mass: 10.0
center_of_mass: [0.0, 0.0, 0.5]
inertia: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]  # kg·m², about the centre of mass: CASPR's <inertia ref="com">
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
  cable_set: original
  conventions: >-
    CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose holds
    the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced locations
    moved by com_location). Gravity 9.81 m/s² along -z.
