# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Kinova Jaco 2 (robots/jaco2.yaml; pip install 'redopt[robots]'): torque
# control (Chapter 3) along the line of jaco2_line, with a trapezoidal speed
# profile (v_max 0.1 m/s, a_max 0.2 m/s^2), from rest at q0, with the
# settings of xarm7_track: the undamped MTN and MBP against MTND and MBPD
# with a strong null-space damping. The statuses say whether each controller
# kept every joint within its range, velocity and torque limits.
#
#   redopt simulate tasks/examples/jaco2_track.yaml --compare
name: jaco2_track
description: Kinova Jaco 2 torque control along a 0.2 m line, trapezoidal speed
robot: jaco2
q0: [4.80, 2.92, 1.00, 4.19, 1.44]
path: {type: line, start: auto, direction: [1, 0.5, 0.2], length: 0.2}
timing: {v_max: 0.1, a_max: 0.2}
simulation:
  method: mbpd
  ts: 0.001
  integrator: semi_implicit
  mtnd: {D: 1000}
  mbpd: {D: 1000, D_next: 1000}
