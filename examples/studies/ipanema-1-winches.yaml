# IPAnema 1 (models/ipanema-1.yaml, as published with CASPR) with its winches moved: the top winches
# (cables 0-3, at x = -2 and x = 2) move towards the middle by top_inward and the bottom ones
# (cables 4-7) up by bottom_raise. Where should the winches go so that the 25 kg platform is held,
# with a margin, over a 2.4 x 1.6 x 1 m task box? A Latin-hypercube sample of 32 designs.
#
#   taut study examples/studies/ipanema-1-winches.yaml --out results/ipanema-study
name: ipanema-1-winches
family:
  base: ipanema-1
  parameters:
    top_inward: {range: [-0.5, 1.0]}                # m towards x = 0 (negative: outwards)
    bottom_raise: {range: [0.0, 0.6]}               # m up
  transforms:
    - move_anchors: {cables: [0, 3], by: [top_inward, 0, 0]}       # the top winches at x = -2
    - move_anchors: {cables: [1, 2], by: [-top_inward, 0, 0]}      # the top winches at x = +2
    - move_anchors: {cables: [4, 5, 6, 7], by: [0, 0, bottom_raise]}
designs: {sample: lhs, count: 32, seed: 1}
evaluation:
  grid: {lower: [-1.2, -0.8, 0.5], upper: [1.2, 0.8, 1.5], count: 7}   # 343 positions
  orientations: [[0, 0, 0], [0, 5, 0]]                                # level, and tilted 5 degrees
  degrees: true
  wrench_box: {lower: [-10, -10, -10, -1, -1, -1], upper: [10, 10, 10, 1, 1, 1]}   # +- 10 N, +- 1 N.m, plus the weight
  reference: {position: [0, 0, 1], box: [10, 10, 10, 1, 1, 1]}
  trajectory: {from: [-1, 0, 1], to: [1, 0, 1], samples: 41}
summary:
  metric: feasible_volume
  pareto: [feasible_volume, margin_min]
