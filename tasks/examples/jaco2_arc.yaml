# yaml-language-server: $schema=../../schemas/task.schema.json
# Kinova Jaco 2 (robots/jaco2.yaml; pip install 'redopt[robots]'): the end
# effector on a horizontal half circle of radius 0.1 m starting at f(q0), at
# the defaults.
#
#   redopt plan tasks/examples/jaco2_arc.yaml -m pgv|wpv|acc
name: jaco2_arc
description: Jaco 2 end effector on a horizontal 0.1 m half circle from f(q0), defaults
robot: jaco2
q0: [4.80, 2.92, 1.00, 4.19, 1.44]
path:
  type: arc
  centre: [0.205749, -0.226945, 0.458219]   # f(q0) + (0.1, 0, 0)
  radius: 0.1
  axes: [[-1, 0, 0], [0, 1, 0]]             # start at f(q0), counter-clockwise from above
  start_angle: 0
  sweep: pi
