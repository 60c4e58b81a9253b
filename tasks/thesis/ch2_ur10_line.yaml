# yaml-language-server: $schema=../../schemas/task.schema.json
# Tables 2.4-2.5 of the thesis: UR10, 0.75 m line, torque and velocity limits
# (Table A.1), joint 6 frozen (n = 5, m = 3), from q0(a) of Table 2.4.
#
# The thesis does not give the line's direction. We chose the unit direction
# (0.6, 0, -0.8): forward and down, in reach along its whole length from all
# three q0 of Table 2.4. Of 11 directions we tried, 4 left the workspace.
# The start is x(0) = f(q0(a)) = (0.30795, 0.50557, 0.99718) m in our model.
# q0(b) and q0(c) are rounded to two decimals in the thesis and put the end
# effector 8.4 and 4.3 mm from it (variants ch2_ur10_line_q0b.yaml, _q0c.yaml).
#
#   redopt plan tasks/thesis/ch2_ur10_line.yaml -m pgv|wpv|acc
name: ch2_ur10_line
description: Table 2.5, UR10 along a 0.75 m line from q0(a) of Table 2.4
robot: ur10
path:
  type: line
  start: [0.307948, 0.505570, 0.997181]
  direction: [0.6, 0.0, -0.8]
  length: 0.75
q0: [0.87, -0.28, -1.29, -2.05, -2.49]
start_tolerance_m: 0.01
planner:
  method: acc
  ds: 0.001
  # redopt's joint-range term is off, and ACC has no damping fallback:
  # the thesis's schemes as written (docs/files.md, "Joint ranges in step 1").
  joint_ranges: {gain: 0}
  # Table 2.5, linear task: PGV delta = 0.3, WPV gamma = 0.3, ACC gamma = 1,
  # delta2 = 0.1, delta1_max = 1000, D = I. On our model these fail: PGV's
  # delta = 0.3 per sample throws the arm off the path at the first step, and
  # ACC's path leaves joint 5's range. The values below are the best of the
  # grids in docs/reproduction.md (python docs/scripts/grid.py ...).
  pgv: {delta: 1.0e-4}
  wpv: {gamma: 0.2}
  acc: {gamma: 0.2, delta2: 1.0, delta1_max: 10000, D: 200, initial_delta: 1.0e-3, fallback_D: []}
limits: {torque: true, velocity: true, position: true}
