# A vertical 0.1 m circle through f(q0) for the UR5 of example-robot-data.
name: ur5_circle
robot: ../ur5.yaml
q0: [0, -1.2, 1.5, -1.9, -1.57]
path:
  type: circle
  centre: [0.625746, 0.209216, 0.289857]   # f(q0) + (0, 0.1, 0)
  radius: 0.1
  axes: [[0, -1, 0], [0, 0, 1]]
  start_angle: 0
  sweep: "2*pi"
