# yaml-language-server: $schema=../../schemas/task.schema.json
# xArm 7 (robots/xarm7.yaml; pip install 'redopt[robots]'): the TCP on a
# 0.2 m line, down and to the side, from an elbow-up pose, at the defaults.
#
#   redopt plan tasks/examples/xarm7_line.yaml -m pgv|wpv|acc
name: xarm7_line
description: xArm 7 TCP on a 0.2 m line from f(q0), defaults of every scheme
robot: xarm7
q0: [0, -0.3, 0, 0.6, 0, 0.9]
path: {type: line, start: auto, direction: [0, 1, -0.3], length: 0.2}
