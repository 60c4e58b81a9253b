# yaml-language-server: $schema=../../schemas/task.schema.json
# Unitree Z1, six arm joints (robots/z1_full.yaml; pip install
# 'redopt[robots]'): the gripper on the 0.15 m line of z1_line while the z
# axis of its frame, across the jaws, turns by 0.4 rad about the gripper's
# pointing direction (world x at q0): m = 5 on n = 6, the rotation about that
# z axis left free. (The pointing direction itself, the frame's x axis,
# cannot be a tool axis here: joint 6 rolls about it and could not turn it;
# redopt says so.)
#
#   redopt plan tasks/examples/z1_axis_line.yaml -m pgv|wpv|acc
name: z1_axis_line
description: Z1 gripper on a 0.15 m line, the jaw axis turning 0.4 rad (m = 5)
robot: z1_full
q0: [0, 1.5, -1.0, -0.5, 0, 0]
path:
  type: line
  start: auto
  direction: [0.3, 1, 0.2]
  length: 0.15
  orientation:
    task: axis
    start: auto
    end: {axis: [1, 0, 0], angle: 0.4}
    tool_axis: [0, 0, 1]
