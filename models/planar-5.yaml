# A planar platform in a vertical plane, held by 5 cables: 3 DOF (x, y, rotation theta about z),
# redundancy 2. Designed by taut as a test case (no physical robot).
#
# Geometry
#   Frame: a 2 m wide, 1.5 m high rectangle in the x-y plane, y up (gravity (0, -9.81) m/s^2, the
#   default for kind planar). Anchors: cable 0 at the bottom-left corner (0, 0), cable 1 at the
#   bottom-right (2, 0), cable 2 at the top-right (2, 1.5), cable 3 at the top middle (1, 1.5),
#   cable 4 at the top-left (0, 1.5).
#   Platform: a 0.3 m wide, 0.2 m high rectangle centred on the reference point, which is also
#   its centre of mass; mass 2 kg. The three upper cables attach straight (top-right corner,
#   top middle, top-left corner); the two lower cables cross: cable 0 from the bottom-left frame
#   corner goes to the platform's bottom-right corner (0.15, -0.10), cable 1 from the bottom-right
#   frame corner to the bottom-left corner (-0.15, -0.10). Crossing the lower pair gives the
#   platform its resistance to rotation (with all five straight, the platform holds its weight
#   only within about 0.05 rad of theta = 0); on a real build the crossed pair runs in two
#   parallel planes. No other pair of cables crosses.
#   Central pose: position (1, 0.75), theta = 0. There A has rank 3 and the platform holds its
#   weight within limits for theta from about -0.79 to 0.79 rad.
#
# Limits 1 N to 100 N.
# Inertia (for dynamics; designed, like the rest): the platform taken as a uniform 0.3 x 0.2 m plate
#   of its 2 kg, I_zz = m/12 · (0.3² + 0.2²) = 0.02167 kg·m² about its centre.
name: planar-5
description: >-
  Planar platform (0.3 x 0.2 m, 2 kg) in a vertical plane on 5 cables from a 2 x 1.5 m frame:
  anchors (0, 0), (2, 0), (2, 1.5), (1, 1.5), (0, 1.5); the upper three attach straight, the
  lower two cross to the opposite bottom corners of the platform. 3 DOF, redundancy 2. Designed
  by taut as a test case. Central pose (1, 0.75), theta = 0.
source: designed by taut (no physical robot)
kind: planar
frame_anchors:
  - [0.0, 0.0]
  - [2.0, 0.0]
  - [2.0, 1.5]
  - [1.0, 1.5]
  - [0.0, 1.5]
platform_attachments:
  - [0.15, -0.10]
  - [-0.15, -0.10]
  - [0.15, 0.10]
  - [0.0, 0.10]
  - [-0.15, 0.10]
tension_limits:
  min: 1.0
  max: 100.0
mass: 2.0
inertia: 0.021666666666666667
