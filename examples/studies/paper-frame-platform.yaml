# The paper's robot (Ouyang & Shang 2016, models/ouyang-shang-2016.yaml, straight pairing) with its
# frame scaled about the cube's centre and its 0.3 x 0.2 x 0.1 m platform resized: which frame and
# platform sizes hold the paper's Table 1 wrench over a fixed task box with the most margin, and
# how much tension does that cost? A full grid of 5 x 5 = 25 designs.
#
#   taut study examples/studies/paper-frame-platform.yaml --out results/paper-study
name: paper-frame-platform
family:
  base: ouyang-shang-2016
  parameters:
    frame_scale: {range: [0.7, 1.3], count: 5}      # the cube's edge, in units of 1 m
    platform_scale: {range: [0.5, 2.5], count: 5}   # the block's size, in units of 0.3 x 0.2 x 0.1 m
  transforms:
    - scale_frame: frame_scale                      # about the centre of the anchors' box (0.5, 0.5, 0.5)
    - scale_platform: platform_scale
designs: grid
evaluation:
  grid: {lower: [0.3, 0.3, 0.3], upper: [0.7, 0.7, 0.7], count: 11}   # the task box, 1331 positions
  orientations: [[2, 3, 1]]                         # the paper's (alpha, beta, gamma)
  degrees: true
  wrenches: [[5.0, 5.5, 5.0, 0.5, 0.4, 0.5]]        # Table 1's first w (A.T = w), as given
  closure: true
  reference:                                        # the largest box w0 +- s (1 N, 0.1 N.m) held at the centre
    position: [0.5, 0.5, 0.5]
    orientation: [2, 3, 1]
    box: [1, 1, 1, 0.1, 0.1, 0.1]
  trajectory:                                       # Fig. 9/10's line x = y = z, with Table 1's w
    from: [0.4, 0.4, 0.4]
    to: [0.6, 0.6, 0.6]
    samples: 51
    orientation: [2, 3, 1]
    wrench: [5.0, 5.5, 5.0, 0.5, 0.4, 0.5]
summary:
  metric: margin_min
  pareto: [margin_min, wrench_box]                  # a small platform keeps the margin, a large one holds more wrench
