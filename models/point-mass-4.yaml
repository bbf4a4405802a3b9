# A point mass moving in a vertical plane, held by 4 cables: 2 DOF, redundancy 2.
# Designed by taut as a small test case (no physical robot).
#
# Geometry
#   Frame: the 1 m square [0, 1]^2 in the x-y plane, y up (gravity (0, -9.81) m/s^2, the default
#   for kind point2); cables 0-3 leave the corners (0, 0), (1, 0), (1, 1), (0, 1), counter-clockwise.
#   Platform: a point mass of 1 kg; all cables end at the point itself.
#   Central pose: position (0.5, 0.5).
#
# Limits 1 N to 100 N.
name: point-mass-4
description: >-
  Point mass of 1 kg in a vertical plane (y up) on 4 cables from the corners (0, 0), (1, 0),
  (1, 1), (0, 1) of a 1 m square; 2 DOF, redundancy 2. Designed by taut as a test case.
  Central pose (0.5, 0.5).
source: designed by taut (no physical robot)
kind: point2
frame_anchors:
  - [0.0, 0.0]
  - [1.0, 0.0]
  - [1.0, 1.0]
  - [0.0, 1.0]
tension_limits:
  min: 1.0
  max: 100.0
mass: 1.0
