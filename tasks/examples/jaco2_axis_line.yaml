# yaml-language-server: $schema=../../schemas/task.schema.json
# Kinova Jaco 2, all six joints (robots/jaco2_full.yaml; pip install
# 'redopt[robots]'): the end effector on the 0.2 m line of jaco2_line while
# its tool axis (the z axis of the end-effector frame) tilts by 0.3 rad
# about the world x axis (m = 5, the roll about the tool axis free; n = 6).
#
#   redopt plan tasks/examples/jaco2_axis_line.yaml -m pgv|wpv|acc
name: jaco2_axis_line
description: Jaco 2 end effector on a 0.2 m line, tool axis tilting 0.3 rad (m = 5)
robot: jaco2_full
q0: [4.80, 2.92, 1.00, 4.19, 1.44, 1.31]
path:
  type: line
  start: auto
  direction: [1, 0.5, 0.2]
  length: 0.2
  orientation:
    task: axis                          # position and tool-axis direction: m = 5
    start: auto                         # the tool axis at q0
    end: {axis: [1, 0, 0], angle: 0.3}  # tilted 0.3 rad about world x
