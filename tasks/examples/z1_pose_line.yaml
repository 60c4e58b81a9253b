# Unitree Z1, six arm joints (robots/z1_full.yaml; pip install
# 'redopt[robots]'): the gripper on the 0.15 m line of z1_line while it
# rolls by 0.4 rad about its own pointing direction (full pose, m = 6 on
# n = 6: no redundancy is left, and the three schemes reduce to J^-1 x').
# A tool-axis task along the gripper (x) is not possible here: joint 6 rolls
# about that axis and could not change it (redopt says so).
#
#   redopt plan tasks/examples/z1_pose_line.yaml -m pgv|wpv|acc
name: z1_pose_line
description: Z1 gripper on a 0.15 m line, rolling 0.4 rad (full pose, m = n = 6)
robot: z1_full
q0: [0, 1.5, -1.0, -0.5, 0, 0]
path:
  type: line
  start: auto
  direction: [0.3, 1, 0.2]
  length: 0.15
  orientation:
    task: pose
    start: auto
    end: {axis: [1, 0, 0], angle: 0.4}   # the gripper points along world x at q0
output: results/z1_pose_line
