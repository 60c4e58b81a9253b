# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Franka Emika Panda (robots/panda.yaml; pip install 'redopt[robots]'):
# torque control (Chapter 3) along a 0.25 m line at up to 0.2 m/s
# (a_max 0.5 m/s^2), every controller setting at its default (docs/files.md,
# "Simulation defaults"): Ts = 1 ms, the semi-implicit update, gains and
# null-space damping from Ts, MBPD, and the start moved to the nearest rest
# equilibrium when one is within 0.5 rad of q0. The statuses say whether
# each controller kept every joint within its range, velocity and torque
# limits.
#
#   redopt simulate tasks/examples/panda_track.yaml --compare
name: panda_track
description: Franka Panda torque control along a 0.25 m line, trapezoidal speed, defaults
robot: panda
q0: [0.0, -0.4, 0.0, -2.2, 0.0, 1.9]
path: {type: line, start: auto, direction: [0, 1, -0.3], length: 0.25}
timing: {v_max: 0.2, a_max: 0.5}
simulation: {}                       # every setting at its default
