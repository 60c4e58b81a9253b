# yaml-language-server: $schema=../../schemas/simulation.schema.json
# xArm 7 (robots/xarm7.yaml; pip install 'redopt[robots]'): torque control
# (Chapter 3) along a line, with a trapezoidal speed profile, every
# controller setting at its default (docs/files.md, "Simulation defaults"):
# Ts = 1 ms, the semi-implicit update, gains and null-space damping from
# Ts, MBPD, and the start moved to the nearest rest equilibrium when one is
# within 0.5 rad of q0. The statuses say whether each controller kept every
# joint within its range, velocity and torque limits.
#
#   redopt simulate tasks/examples/xarm7_track.yaml --compare
name: xarm7_track
description: xArm 7 torque control along a 0.2 m line, trapezoidal speed, defaults
robot: xarm7
q0: [0, -0.3, 0, 0.6, 0, 0.9]
path: {type: line, start: auto, direction: [0, 1, -0.3], length: 0.2}
timing: {v_max: 0.1, a_max: 0.2}
simulation: {}                       # every setting at its default
