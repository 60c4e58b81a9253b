# Table 2.1 of the thesis: minimum time along the line x(s) = (a s, b - s),
# s in [0, 1], a = 0.75 m, from q0 = (pi/4, pi/4, pi/4), torque limits only,
# rest to rest. b = (1 + sqrt 2)/2 ~ 1.2071 m makes x(0) = f(q0) exactly
# (the thesis prints it rounded to 1.2).
#
#   redopt plan tasks/thesis/ch2_3r_line.yaml                       # ACC (Table 2.1 params)
#   redopt plan tasks/thesis/ch2_3r_line.yaml -m pgv --set planner.delta=0
#   redopt plan tasks/thesis/ch2_3r_line.yaml -m pgv --set planner.delta=0.005
#   redopt plan tasks/thesis/ch2_3r_line.yaml -m wpv              # gamma = 1.3 (planner.wpv)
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
  # ACC, Table 2.1: gamma = 0.8, delta2 = 0.1, delta1_max = 100, D = 0.5 I
  acc: {gamma: 0.8, delta2: 0.1, delta1_max: 100, D: 0.5}
  # PGV, Table 2.1: delta = 0.005 (per path sample); delta = 0 is the plain pseudoinverse
  pgv: {delta: 0.005}
  # WPV, Table 2.1: gamma = 1.3
  wpv: {gamma: 1.3}
topp:
  rest_to_rest: true      # grid: the 1001 step-1 samples
limits:
  torque: true
  velocity: false         # Table 2.1 uses the torque limits only
  position: false
  torque_scale: 1.0
  velocity_scale: 1.0
output: results/ch2_3r_line
