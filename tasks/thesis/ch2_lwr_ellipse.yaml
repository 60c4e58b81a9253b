# yaml-language-server: $schema=../../schemas/task.schema.json
# Table 2.7 of the thesis: KUKA LWR IV, ellipse with semi-axes 0.2 and 0.1 m,
# from q0 = (1.15, -0.54, 0.10, 1.47, -0.30, 0.76) rad, torque and velocity
# limits, joint 7 frozen.
#
# The thesis gives x0 = (0.2, 0.6, 0.2) m for this q0; in our model
# f(q0) = (0.20226, 0.59794, 0.20161) m, 3.5 mm away (q0 is rounded to two
# decimals). The ellipse starts at f(q0). The thesis does not give its
# plane. We put it in the vertical plane y = 0.598 m, major axis along x,
# minor axis along z, centre f(q0) - 0.2 x, one full turn. Of 12 placements
# through f(q0) that we tried, 4 stay in reach and within the joint ranges.
name: ch2_lwr_ellipse
description: Table 2.7, LWR IV along an ellipse (0.2 m x 0.1 m)
robot: lwr4
path:
  type: ellipse
  centre: [0.002257, 0.597941, 0.201614]
  semi_axes: [0.2, 0.1]
  axes: [[1, 0, 0], [0, 0, 1]]
  start_angle: 0
  sweep: "2*pi"
q0: [1.15, -0.54, 0.10, 1.47, -0.30, 0.76]
planner:
  method: acc
  ds: 0.001
  # redopt's joint-range term is off, and ACC has no damping fallback:
  # the thesis's schemes as written (docs/files.md, "Joint ranges in step 1").
  joint_ranges: {gain: 0}
  # Table 2.7, ellipse: PGV delta = 0.6, WPV gamma = 0.35, ACC gamma = 0.5,
  # delta2 = 0.4, delta1_max = 100, D = 5 I. On our model PGV's delta = 0.6
  # per sample throws the arm off the path, and the WPV and ACC paths leave
  # the joint ranges. The values below are the best of the grids in
  # docs/reproduction.md.
  pgv: {delta: 3.0e-4}
  wpv: {gamma: 0.2}
  acc: {gamma: 0.2, delta2: 0.4, delta1_max: 10000, D: 50.0, fallback_D: []}
limits: {torque: true, velocity: true, position: true}
