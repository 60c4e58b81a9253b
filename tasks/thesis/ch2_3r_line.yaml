# yaml-language-server: $schema=../../schemas/task.schema.json
# Table 2.1 of the thesis: minimum time along the line x(s) = (a s, b - s),
# s in [0, 1], a = 0.75 m, from q0 = (pi/4, pi/4, pi/4), torque limits only,
# rest to rest. b = (1 + sqrt 2)/2 ~ 1.2071 m makes x(0) = f(q0) exactly
# (the thesis prints it rounded to 1.2).
#
# Q_gamma (2.17) is computed entry by entry (q_gamma: entrywise), an emulation
# of what the thesis's code apparently computed: with it the WPV and ACC rows
# of Table 2.1 are reproduced. The text's matrix power is one --set away:
# --set planner.acc.q_gamma=matrix (docs/reproduction.md has both readings).
#
#   redopt plan tasks/thesis/ch2_3r_line.yaml                       # ACC: 0.3846 s
#   redopt plan tasks/thesis/ch2_3r_line.yaml -m pgv --set planner.pgv.delta=0
#   redopt plan tasks/thesis/ch2_3r_line.yaml -m pgv                # delta = 0.005
#   redopt plan tasks/thesis/ch2_3r_line.yaml -m wpv                # gamma = 1.3
name: ch2_3r_line
description: Table 2.1, 3R planar arm along a 1.25 m line, torque limits only
robot: ../../robots/planar3r.yaml
path:
  type: line
  start: [0, "(1 + sqrt(2))/2"]
  end: [0.75, "(1 + sqrt(2))/2 - 1"]
q0: ["pi/4", "pi/4", "pi/4"]
planner:
  method: acc
  ds: 0.001
  # redopt's joint-range term is off, and ACC has no damping fallback:
  # the thesis's schemes as written (docs/files.md, "Joint ranges in step 1").
  joint_ranges: {gain: 0}
  # ACC, Table 2.1: gamma = 0.8, delta2 = 0.1, delta1_max = 100, D = 0.5 I
  acc: {gamma: 0.8, delta2: 0.1, delta1_max: 100, D: 0.5, q_gamma: entrywise, fallback_D: []}
  # PGV, Table 2.1: delta = 0.005 (per path sample); delta = 0 is the plain pseudoinverse
  pgv: {delta: 0.005}
  # WPV, Table 2.1: gamma = 1.3
  wpv: {gamma: 1.3, q_gamma: entrywise}
topp:
  rest_to_rest: true
  # 8001 grid points: t_f within 0.1 % of its converged value (the 1001 step-1
  # samples read 0.1-0.5 % high); --set topp.refine_tolerance=1e-4 converges.
  gridpoints: 8001
limits:
  torque: true
  velocity: false         # Table 2.1 uses the torque limits only
  position: false
  torque_scale: 1.0
  velocity_scale: 1.0
