# A spatial RPRR arm (tests/data/rpr_arm.urdf): revolute, prismatic, revolute,
# revolute; for tests of mixed joints.
name: rprr
kinematics:
  urdf: {file: rpr_arm.urdf, end_effector: tool}
gravity: [0, 0, -9.81]
task: position
