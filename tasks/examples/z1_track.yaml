# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Unitree Z1 (robots/z1.yaml; pip install 'redopt[robots]'): torque
# control (Chapter 3) along the line of z1_line, with a trapezoidal speed
# profile (v_max 0.1 m/s, a_max 0.2 m/s^2), from rest at q0, with the
# settings of xarm7_track: the undamped MTN and MBP against MTND and MBPD
# with a strong null-space damping. The statuses say whether each controller
# kept every joint within its range, velocity and torque limits.
#
#   redopt simulate tasks/examples/z1_track.yaml --compare
name: z1_track
description: Unitree Z1 torque control along a 0.15 m line, trapezoidal speed
robot: z1
q0: [0, 1.5, -1.0, -0.5, 0]
path: {type: line, start: auto, direction: [0.3, 1, 0.2], length: 0.15}
timing: {v_max: 0.1, a_max: 0.2}
simulation:
  method: mbpd
  ts: 0.001
  integrator: semi_implicit
  mtnd: {D: 1000}
  mbpd: {D: 1000, D_next: 1000}
