# yaml-language-server: $schema=../../schemas/task.schema.json
# A URDF robot: the Franka Panda of example-robot-data (robots/panda.yaml;
# pip install 'redopt[robots]'), TCP on a horizontal circle of radius 0.1 m,
# torque and velocity limits from the URDF, joints 7-9 frozen (n = 6, m = 3).
#
#   redopt plan tasks/examples/panda_circle.yaml -m pgv|wpv|acc
name: panda_circle
description: Panda TCP on a 0.1 m horizontal circle, from a standard ready pose
robot: panda
path:
  type: circle
  centre: [0.454198, 0.1, 0.448716]   # f(q0) + (0, 0.1, 0)
  radius: 0.1
  axes: [[0, -1, 0], [1, 0, 0]]       # start at f(q0), counter-clockwise seen from above
  start_angle: 0
  sweep: "2*pi"
q0: [0.0, -0.4, 0.0, -2.2, 0.0, 1.9]
planner:
  acc: {gamma: 0.5, delta2: 0.1, delta1_max: 100, D: 5}
limits: {torque: true, velocity: true, position: true}
