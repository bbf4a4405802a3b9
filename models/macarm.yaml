# MACARM (Mayhew et al., 2005), a cable robot for upper-limb rehabilitation, 6-DOF with 8 cables,
# as published with CASPR (data/model_config/models/SCDM/spatial_manipulators/MACARM).
#
# Geometry
#   Frame: a 2.34 m cube with the base-frame origin at one corner, so the cube is [0, 2.34]^3 m
#   (as in CASPR); a frame anchor at each vertex.
#   Platform: a 0.51 x 0.33 x 0.05 m block centred on the reference point, attachments at its
#   vertices (+-0.255, +-0.165, +-0.025) m.
#   Straight pairing: cable i joins the frame vertex and the platform vertex in the same octant,
#   measured from the centres. Cable order by octant bits i = 4*X + 2*Y + Z (X, Y, Z = 1 on the
#   high side of x, y, z), CASPR's order.
#   Central pose: position (1.17, 1.17, 1.17), the cube's centre, identity orientation.
#
# Limits 0 N to 310 N. Mass: the publication gives none (CASPR's model file says so and carries a
#   1 kg placeholder), so none is given here: add yours, or pass the load as a force to wrench().
name: macarm
description: >-
  MACARM, 6 DOF, 8 cables, from CASPR: frame the 2.34 m cube [0, 2.34]^3 (origin at a corner),
  an anchor at each vertex; platform a 0.51 x 0.33 x 0.05 m block with a cable at each vertex;
  straight pairing, cable order by octant bits 4*X + 2*Y + Z. No mass (none published).
  Central pose (1.17, 1.17, 1.17).
source: >-
  D. Mayhew, B. Bachrach, W. Z. Rymer and R. F. Beer, "Development of the MACARM - a novel cable
  robot for upper limb neurorehabilitation", IEEE International Conference on Rehabilitation
  Robotics (ICORR), 2005, pp. 299-302. Geometry and limits as published with CASPR (D. Lau et al.,
  https://github.com/darwinlau/CASPR), model MACARM.
kind: spatial
frame_anchors:
  - [0.0, 0.0, 0.0]
  - [0.0, 0.0, 2.34]
  - [0.0, 2.34, 0.0]
  - [0.0, 2.34, 2.34]
  - [2.34, 0.0, 0.0]
  - [2.34, 0.0, 2.34]
  - [2.34, 2.34, 0.0]
  - [2.34, 2.34, 2.34]
platform_attachments:
  - [-0.255, -0.165, -0.025]
  - [-0.255, -0.165, 0.025]
  - [-0.255, 0.165, -0.025]
  - [-0.255, 0.165, 0.025]
  - [0.255, -0.165, -0.025]
  - [0.255, -0.165, 0.025]
  - [0.255, 0.165, -0.025]
  - [0.255, 0.165, 0.025]
tension_limits:
  min: 0.0
  max: 310.0
