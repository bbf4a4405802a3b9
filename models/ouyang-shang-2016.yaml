# The 6-DOF, 8-cable robot of the simulations in Ouyang & Shang (2016), section 5.
#
# Geometry
#   Frame: the cube [0, 1]^3 m, a winch (frame anchor) at each of its 8 vertices.
#   Platform: a 0.3 x 0.2 x 0.1 m block (x by y by z) centred on the platform reference point,
#   a cable at each of its 8 vertices, so attachments are (+-0.15, +-0.10, +-0.05) m.
#
# Cable pairing ("straight"): the paper does not say which frame vertex joins which platform
#   vertex. Here cable i joins the frame vertex and the platform vertex in the same octant,
#   measured from the centres (0.5, 0.5, 0.5) of the cube and (0, 0, 0) of the block.
#
# Cable order: cable i (0-based) has octant bits i = 4*X + 2*Y + Z, where X, Y, Z are 1 on the
#   high side of x, y, z: cable 0 at (0, 0, 0), cable 1 at (0, 0, 1), ..., cable 7 at (1, 1, 1)
#   (the order CASPR uses for MACARM).
#
# Limits: 1 N to 540 N for every cable. Mass: the paper gives none (its tables fix the full
#   wrench w of A.T = w, gravity included), so none is given here and wrench() adds no gravity.
# Orientation of the paper: (alpha, beta, gamma) = (2, 3, 1) degrees, R = Rz.Ry.Rx.
name: ouyang-shang-2016
description: >-
  6-DOF, 8-cable robot of Ouyang & Shang (2016), section 5: frame the cube [0, 1]^3 m with a
  winch at each vertex; platform a 0.3 x 0.2 x 0.1 m block centred on the reference point with
  a cable at each vertex. Straight pairing (an assumption: the paper does not give it): cable i
  joins the frame vertex and the platform vertex in the same octant, measured from the centres.
  Cable order by octant bits 4*X + 2*Y + Z. No mass (the paper's wrenches are the full w).
source: >-
  B. Ouyang and W. Shang, "Rapid Optimization of Tension Distribution for Cable-Driven Parallel
  Manipulators with Redundant Cables", Chinese Journal of Mechanical Engineering, 2016,
  section 5 (robot, limits and poses of the simulations).
kind: spatial
frame_anchors:
  - [0.0, 0.0, 0.0]
  - [0.0, 0.0, 1.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 1.0, 1.0]
  - [1.0, 0.0, 0.0]
  - [1.0, 0.0, 1.0]
  - [1.0, 1.0, 0.0]
  - [1.0, 1.0, 1.0]
platform_attachments:
  - [-0.15, -0.10, -0.05]
  - [-0.15, -0.10, 0.05]
  - [-0.15, 0.10, -0.05]
  - [-0.15, 0.10, 0.05]
  - [0.15, -0.10, -0.05]
  - [0.15, -0.10, 0.05]
  - [0.15, 0.10, -0.05]
  - [0.15, 0.10, 0.05]
tension_limits:
  min: 1.0
  max: 540.0
