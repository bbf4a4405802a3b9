# IPAnema 1 with its winches moved as in ipanema-1-winches.yaml, chosen by scipy's differential
# evolution: the largest feasible volume of the task box subject to a margin of at least 5 N
# everywhere in it (each generation's proposals are evaluated together, on Dask).
#
#   taut study examples/studies/ipanema-1-optimise.yaml --out results/ipanema-optimise
name: ipanema-1-optimise
family:
  base: ipanema-1
  parameters:
    top_inward: {range: [-0.5, 1.0]}
    bottom_raise: {range: [0.0, 0.6]}
  transforms:
    - move_anchors: {cables: [0, 3], by: [top_inward, 0, 0]}
    - move_anchors: {cables: [1, 2], by: [-top_inward, 0, 0]}
    - move_anchors: {cables: [4, 5, 6, 7], by: [0, 0, bottom_raise]}
designs:
  optimise:
    maximise: feasible_volume
    subject_to: {margin_min: {min: 5}}
    population: 4                                   # 4 x 2 parameters = 8 designs per generation
    generations: 5
    seed: 3
evaluation:
  grid: {lower: [-1.2, -0.8, 0.5], upper: [1.2, 0.8, 1.5], count: 7}
  orientations: [[0, 0, 0], [0, 5, 0]]
  degrees: true
  wrench_box: {lower: [-10, -10, -10, -1, -1, -1], upper: [10, 10, 10, 1, 1, 1]}
summary:
  pareto: [feasible_volume, margin_min]
