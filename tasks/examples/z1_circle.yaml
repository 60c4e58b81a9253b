# yaml-language-server: $schema=../../schemas/task.schema.json
# Unitree Z1 (robots/z1.yaml; pip install 'redopt[robots]'): the gripper on
# a vertical circle of radius 0.08 m through f(q0), at the defaults.
#
#   redopt plan tasks/examples/z1_circle.yaml -m pgv|wpv|acc
name: z1_circle
description: Z1 gripper on a vertical 0.08 m circle through f(q0), defaults of every scheme
robot: z1
q0: [0, 1.5, -1.0, -0.5, 0]
path:
  type: circle
  centre: [0.364082, 0.08, 0.398131]   # f(q0) + (0, 0.08, 0)
  radius: 0.08
  axes: [[0, -1, 0], [0, 0, 1]]        # start at f(q0), in the y-z plane
  start_angle: 0
  sweep: "2*pi"
