# yaml-language-server: $schema=../../schemas/simulation.schema.json
# xArm 7, all 7 joints (robots/xarm7_full.yaml; pip install 'redopt[robots]'):
# torque control (Chapter 3) of the full pose (m = 6, one degree of
# redundancy) along the path of xarm7_pose_line: the TCP on a 0.2 m line
# while the tool turns 0.5 rad about world z, with a trapezoidal speed
# profile along the line (v_max 0.1 m/s, a_max 0.2 m/s^2); the orientation
# follows at its constant rate per metre. Every controller setting at its
# default (docs/files.md, "Simulation defaults"). The table adds the largest
# orientation error, the angle between the desired and the reached
# orientation, from the rotation matrices.
#
#   redopt simulate tasks/examples/xarm7_pose_track.yaml --compare
name: xarm7_pose_track
description: xArm 7 pose (m = 6) torque control along a 0.2 m line turning 0.5 rad
robot: xarm7_full
q0: [0, -0.3, 0, 0.6, 0, 0.9, 0]
path:
  type: line
  start: auto
  direction: [0, 1, -0.3]
  length: 0.2
  orientation:
    task: pose                          # position and orientation: m = 6
    start: auto                         # the orientation at q0
    end: {axis: [0, 0, 1], angle: 0.5}  # the start, turned 0.5 rad about world z
timing: {v_max: 0.1, a_max: 0.2}
simulation: {}                          # every setting at its default
