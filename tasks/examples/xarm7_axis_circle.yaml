# yaml-language-server: $schema=../../schemas/task.schema.json
# xArm 7 (robots/xarm7.yaml, joint 7 frozen; pip install 'redopt[robots]'):
# the TCP on the vertical circle of xarm7_circle while the tool axis keeps
# its direction at q0 (m = 5: position and tool-axis direction, the roll
# about the axis left free), on n = 6 joints.
#
#   redopt plan tasks/examples/xarm7_axis_circle.yaml -m pgv|wpv|acc
name: xarm7_axis_circle
description: xArm 7 TCP on a vertical 0.1 m circle, tool axis held (m = 5)
extends: xarm7_circle.yaml
path:
  orientation:
    task: axis               # position and the direction of the tool axis: m = 5
    start: auto              # the tool axis at q0
    end: same                # held along the whole path
    tool_axis: [0, 0, 1]     # the z axis of link_eef
