# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Unitree Z1 (robots/z1.yaml; pip install 'redopt[robots]'): torque control
# (Chapter 3) along a line, with a trapezoidal speed profile, every
# controller setting at its default (docs/files.md, "Simulation defaults"):
# Ts = 1 ms, the semi-implicit update, gains and null-space damping from
# Ts, MBPD, and the start moved to the nearest rest equilibrium when one is
# within 0.5 rad of q0. The statuses say whether each controller kept every
# joint within its range, velocity and torque limits.
#
#   redopt simulate tasks/examples/z1_track.yaml --compare
name: z1_track
description: Unitree Z1 torque control along a 0.15 m line, trapezoidal speed
robot: z1
q0: [0, 1.5, -1.0, -0.5, 0]
path: {type: line, start: auto, direction: [0.3, 1, 0.2], length: 0.15}
timing: {v_max: 0.1, a_max: 0.2}
simulation: {}                       # every setting at its default
