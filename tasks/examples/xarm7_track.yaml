# yaml-language-server: $schema=../../schemas/simulation.schema.json
# xArm 7 (robots/xarm7.yaml; pip install 'redopt[robots]'): torque control
# (Chapter 3) of the TCP along the 0.2 m line of xarm7_line, with a
# trapezoidal speed profile (v_max 0.1 m/s, a_max 0.2 m/s^2), from rest at
# q0. At rest at q0, gravity acts in the null space, and the light wrist
# joints pick up speed fast: the undamped MTN and MBP diverge (as Chapter 3
# finds for local schemes), while MTND and MBPD with a strong null-space
# damping D = 1000 I at Ts = 1 ms keep every limit. The statuses say whether
# each controller kept every joint within its range, velocity and torque
# limits.
#
#   redopt simulate tasks/examples/xarm7_track.yaml --compare
name: xarm7_track
description: xArm 7 torque control along a 0.2 m line, trapezoidal speed, defaults
robot: xarm7
q0: [0, -0.3, 0, 0.6, 0, 0.9]
path: {type: line, start: auto, direction: [0, 1, -0.3], length: 0.2}
timing: {v_max: 0.1, a_max: 0.2}
simulation:
  method: mbpd
  ts: 0.001
  integrator: semi_implicit
  mtnd: {D: 1000}
  mbpd: {D: 1000, D_next: 1000}
