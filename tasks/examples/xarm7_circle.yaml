# yaml-language-server: $schema=../../schemas/task.schema.json
# xArm 7 (robots/xarm7.yaml; pip install 'redopt[robots]'): the TCP on a
# vertical circle of radius 0.1 m through f(q0), at the defaults. The wrist
# (joint 5) turns far under WPV's inertia weight: the joint-range term of
# step 1 keeps it in its range, and step 2 refines its grid once (see the
# notes that `redopt plan` prints). Without a method, the plan is the path
# optimum (0.4120 s), seeded by PGV, WPV and ACC; -m pgv|wpv|acc keeps one.
#
#   redopt plan tasks/examples/xarm7_circle.yaml [-m pgv|wpv|acc|collocation]
name: xarm7_circle
description: xArm 7 TCP on a vertical 0.1 m circle through f(q0), defaults of every scheme
robot: xarm7
q0: [0, -0.3, 0, 0.6, 0, 0.9]
path:
  type: circle
  centre: [0.356032, 0.100004, 0.313235]   # f(q0) + (0, 0.1, 0)
  radius: 0.1
  axes: [[0, -1, 0], [0, 0, 1]]            # start at f(q0), in the y-z plane
  start_angle: 0
  sweep: "2*pi"
