# yaml-language-server: $schema=../../schemas/task.schema.json
# xArm 7, all seven joints (robots/xarm7_full.yaml; pip install
# 'redopt[robots]'): a 6-D line. The TCP moves 0.2 m along a line while the
# tool turns by 0.5 rad about the world's vertical (a slerp at a constant
# rate), m = 6 on n = 7 joints. The check reports the orientation error in rad.
#
#   redopt plan tasks/examples/xarm7_pose_line.yaml -m pgv|wpv|acc
name: xarm7_pose_line
description: xArm 7 TCP on a 0.2 m line, turning 0.5 rad about z (full pose, m = 6)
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
