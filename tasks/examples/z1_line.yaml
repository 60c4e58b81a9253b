# yaml-language-server: $schema=../../schemas/task.schema.json
# Unitree Z1 (robots/z1.yaml; pip install 'redopt[robots]'): the gripper on
# a 0.15 m line from its position at a folded working pose, at the defaults.
#
#   redopt plan tasks/examples/z1_line.yaml -m pgv|wpv|acc
name: z1_line
description: Z1 gripper on a 0.15 m line from f(q0), defaults of every scheme
robot: z1
q0: [0, 1.5, -1.0, -0.5, 0]
path: {type: line, start: auto, direction: [0.3, 1, 0.2], length: 0.15}
