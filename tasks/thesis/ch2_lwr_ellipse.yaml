# Table 2.7 of the thesis: KUKA LWR IV, ellipse with semi-axes 0.2 and 0.1 m,
# from q0 = (1.15, -0.54, 0.10, 1.47, -0.30, 0.76) rad, torque and velocity
# limits, joint 7 frozen.
#
# The thesis gives x0 = (0.2, 0.6, 0.2) m for this q0; in our model
# f(q0) = (0.20226, 0.59794, 0.20161) m, 3.5 mm away (q0 is rounded to two
# decimals). The ellipse starts at f(q0). The thesis does not give its
# plane: we put the major axis along y, toward the base, and the minor axis
# along z. Centre f(q0) - 0.2 y, one full turn.
name: ch2_lwr_ellipse
description: Table 2.7, LWR IV along an ellipse (0.2 m x 0.1 m)
robot: lwr4
path:
  type: ellipse
  centre: [0.202257, 0.397941, 0.201614]
  semi_axes: [0.2, 0.1]
  axes: [[0, 1, 0], [0, 0, 1]]
  start_angle: 0
  sweep: "2*pi"
q0: [1.15, -0.54, 0.10, 1.47, -0.30, 0.76]
planner:
  method: acc
  ds: 0.001
  # Table 2.7, ellipse: PGV delta = 0.6, WPV gamma = 0.35,
  # ACC gamma = 0.5, delta2 = 0.4, delta1_max = 100, D = 5 I.
  delta: 0.6
  gamma: 0.5
  delta2: 0.4
  delta1_max: 100
  D: 5.0
limits: {torque: true, velocity: true, position: true}
output: results/ch2_lwr_ellipse
