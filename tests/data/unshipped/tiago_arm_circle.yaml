# A vertical 0.1 m circle through f(q0) for TIAGo's arm (not shipped).
name: tiago_arm_circle
robot: ../tiago_arm.yaml
q0: [0.2, 0.3, -1.0, 1.5, 0, 0.5]
path:
  type: circle
  centre: [0.527748, -0.327503, 0.638525]   # f(q0) + (0, 0.1, 0)
  radius: 0.1
  axes: [[0, -1, 0], [0, 0, 1]]
  start_angle: 0
  sweep: "2*pi"
