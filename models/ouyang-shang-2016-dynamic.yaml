# The robot of Ouyang & Shang (2016), section 5 (models/ouyang-shang-2016.yaml: the same frame,
# platform, pairing, cable order and limits), with a platform mass and inertia for dynamics.
#
# ASSUMED VALUES, for the example: the paper gives no mass and no inertia (its tables fix the full
#   wrench w). The platform is taken to be a solid aluminium block (density 2700 kg/m³) of the
#   paper's 0.3 x 0.2 x 0.1 m, centred on the reference point:
#     mass m = 2700 · 0.3 · 0.2 · 0.1 = 16.2 kg,
#     inertia about its centre, the box's principal axes along the platform frame's:
#     Ixx = m/12 · (0.2² + 0.1²) = 0.0675, Iyy = m/12 · (0.3² + 0.1²) = 0.135,
#     Izz = m/12 · (0.3² + 0.2²) = 0.1755 kg·m².
#   Gravity 9.81 m/s² along -z (the cube's z up).
# Home pose: the centre of the cube, the paper's orientation (2°, 3°, 1°).
name: ouyang-shang-2016-dynamic
description: >-
  6-DOF, 8-cable robot of Ouyang & Shang (2016), section 5: frame the cube [0, 1]^3 m with a
  winch at each vertex; platform a 0.3 x 0.2 x 0.1 m block centred on the reference point with
  a cable at each vertex. Straight pairing (an assumption: the paper does not give it): cable i
  joins the frame vertex and the platform vertex in the same octant, measured from the centres.
  Cable order by octant bits 4*X + 2*Y + Z. Mass and inertia ASSUMED for dynamics examples: a
  solid aluminium block of the paper's size (16.2 kg); the paper gives none.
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
mass: 16.2
center_of_mass: [0.0, 0.0, 0.0]
inertia: [[0.0675, 0.0, 0.0], [0.0, 0.135, 0.0], [0.0, 0.0, 0.1755]]
gravity: [0.0, 0.0, -9.81]
home_pose:
  position: [0.5, 0.5, 0.5]
  orientation: [0.03490658503988659, 0.05235987755982989, 0.017453292519943295]
