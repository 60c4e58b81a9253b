# The best of `redopt tune` on /work/main/tasks/thesis/ch2_3r_line.yaml (duration_s = 0.5368977566647424).
# Reproduce: redopt plan nan/best.yaml
name: ch2_3r_line
description: Table 2.1, 3R planar arm along a 1.25 m line, torque limits only
robot: /work/main/robots/planar3r.yaml
path:
  type: line
  start:
  - 0
  - (1 + sqrt(2))/2
  end:
  - 0.75
  - (1 + sqrt(2))/2 - 1
q0:
- pi/4
- pi/4
- pi/4
planner:
  method: pgv
  ds: 0.001
  joint_ranges:
    gain: 0
  acc:
    gamma: 0.8
    delta2: 0.1
    delta1_max: 100
    D: 0.5
    q_gamma: entrywise
    fallback_D: []
  pgv:
    delta: 0.01
  wpv:
    gamma: 1.3
    q_gamma: entrywise
topp:
  rest_to_rest: true
  gridpoints: 8001
limits:
  torque: true
  velocity: false
  position: false
  torque_scale: 1.0
  velocity_scale: 1.0
output: results/ch2_3r_line
