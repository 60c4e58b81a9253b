# Tables 2.6-2.7 of the thesis: KUKA LWR IV, 0.66 m line from
# x0 = (-0.4, 0.25, 0.3) m, torque and velocity limits (Table B.1), joint 7
# frozen (n = 6, m = 3), from q0(a) of Table 2.6.
#
# The thesis does not give the direction; we chose +x (end at
# (0.26, 0.25, 0.3) m), in reach along the whole line. f(q0(a)) is 2.0 mm
# from x0 in our model (Table 2.6 rounds q0 to two decimals); the planner
# closes the gap before step 1 (start_tolerance_m).
name: ch2_lwr_line
description: Table 2.7, LWR IV along a 0.66 m line from x0 = (-0.4, 0.25, 0.3) m
robot: lwr4
path:
  type: line
  start: [-0.4, 0.25, 0.3]
  direction: [1, 0, 0]
  length: 0.66
q0: [-1.12, 1.80, -0.55, 1.71, 2.43, 0.29]
start_tolerance_m: 0.01
planner:
  method: acc
  ds: 0.001
  # Table 2.7, linear task: PGV delta = 0.3, WPV gamma = 1,
  # ACC gamma = 0.5, delta2 = 0.4, delta1_max = 100, D = 5 I.
  delta: 0.3
  gamma: 0.5
  delta2: 0.4
  delta1_max: 100
  D: 5.0
limits: {torque: true, velocity: true, position: true}
output: results/ch2_lwr_line
