# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Kinova Jaco 2 (robots/jaco2.yaml; pip install 'redopt[robots]'): torque control
# (Chapter 3) along a line, with a trapezoidal speed profile, every
# controller setting at its default (docs/files.md, "Simulation defaults"):
# Ts = 1 ms, the semi-implicit update, gains and null-space damping from
# Ts, MBPD, and the start moved to the nearest rest equilibrium when one is
# within 0.5 rad of q0. The statuses say whether each controller kept every
# joint within its range, velocity and torque limits.
#
#   redopt simulate tasks/examples/jaco2_track.yaml --compare
name: jaco2_track
description: Kinova Jaco 2 torque control along a 0.2 m line, trapezoidal speed
robot: jaco2
q0: [4.80, 2.92, 1.00, 4.19, 1.44]
path: {type: line, start: auto, direction: [1, 0.5, 0.2], length: 0.2}
timing: {v_max: 0.1, a_max: 0.2}
simulation: {}                       # every setting at its default
