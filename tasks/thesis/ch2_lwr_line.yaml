# yaml-language-server: $schema=../../schemas/task.schema.json
# Tables 2.6-2.7 of the thesis: KUKA LWR IV, 0.66 m line from
# x0 = (-0.4, 0.25, 0.3) m, torque and velocity limits (Table B.1), joint 7
# frozen (n = 6, m = 3), from q0(a) of Table 2.6.
#
# The thesis does not give the direction. We chose (0.8, 0, 0.6): the end is
# (0.128, 0.25, 0.696) m. Of 16 directions we tried with the plain
# pseudoinverse, it is one of four along which the joints of q0(a), (b) and (c)
# stay within Table B.1's ranges and the path stays in reach. f(q0(a)) is 2.0 mm
# from x0 in our model (Table 2.6 rounds q0 to two decimals); the planner
# closes the gap before step 1 (start_tolerance_m).
name: ch2_lwr_line
description: Table 2.7, LWR IV along a 0.66 m line from x0 = (-0.4, 0.25, 0.3) m
robot: lwr4
path:
  type: line
  start: [-0.4, 0.25, 0.3]
  direction: [0.8, 0, 0.6]
  length: 0.66
q0: [-1.12, 1.80, -0.55, 1.71, 2.43, 0.29]
start_tolerance_m: 0.01
planner:
  method: acc
  ds: 0.001
  # redopt's joint-range term is off, and ACC has no damping fallback:
  # the thesis's schemes as written (docs/files.md, "Joint ranges in step 1").
  joint_ranges: {gain: 0}
  # Table 2.7, linear task: PGV delta = 0.3, WPV gamma = 1, ACC gamma = 0.5,
  # delta2 = 0.4, delta1_max = 100, D = 5 I. On our model PGV's delta = 0.3
  # per sample throws the arm off the path at the first step, and WPV's and
  # ACC's paths leave the joint ranges. The values below are the best of the
  # grids in docs/reproduction.md (python docs/scripts/grid.py ...).
  pgv: {delta: 3.0e-5}
  wpv: {gamma: 0.0}
  acc: {gamma: 0.0, delta2: 0.4, delta1_max: 10000, D: 0.0, fallback_D: []}
limits: {torque: true, velocity: true, position: true}
