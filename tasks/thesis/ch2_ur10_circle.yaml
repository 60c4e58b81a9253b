# yaml-language-server: $schema=../../schemas/task.schema.json
# Table 2.5 of the thesis: UR10, circle of radius 0.25 m in an xz plane,
# torque and velocity limits (Table A.1), joint 6 frozen, q0 from the search
# of eq. (2.29).
#
# The thesis gives neither the centre nor the seed. We seed the search at
# q0(a) of Table 2.4 and put the circle through that configuration's
# end-effector position x(0) = (0.30795, 0.50557, 0.99718) m: centre 0.25 m
# below it, axes z (start) and x, one full turn.
name: ch2_ur10_circle
description: Table 2.5, UR10 along a circle R = 0.25 m in an xz plane, q0 searched
robot: ur10
path:
  type: circle
  centre: [0.307948, 0.505570, 0.747181]
  radius: 0.25
  axes: [[0, 0, 1], [1, 0, 0]]
  start_angle: 0
  sweep: "2*pi"
q0: {auto: {seed: [0.87, -0.28, -1.29, -2.05, -2.49], gamma: 0.2, delta1: 10000}}
planner:
  method: acc
  ds: 0.001
  # redopt's joint-range term is off, and ACC has no damping fallback:
  # the thesis's schemes as written (docs/files.md, "Joint ranges in step 1").
  joint_ranges: {gain: 0}
  # Table 2.5, circular task: PGV delta = 0.2, WPV gamma = 0.4, ACC gamma = 1,
  # delta2 = 0.2, delta1_max = 1000, D = I. On our model PGV's delta = 0.2 per
  # sample throws the arm off the path at the first step, and ACC's path
  # leaves the path (path_lost). The values below are the best of the grids
  # in docs/reproduction.md. The search of q0 has its own gamma and delta1
  # (gamma 0.2, delta1 1e4), so every method starts from the same q0.
  pgv: {delta: 1.0e-4}
  wpv: {gamma: 0.2}
  acc: {gamma: 0.2, delta2: 0.2, delta1_max: 10000, D: 500, fallback_D: []}
limits: {torque: true, velocity: true, position: true}
