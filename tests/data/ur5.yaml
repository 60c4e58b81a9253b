# A UR5 from example-robot-data: an arm the project does not ship (its tool
# frame on the axis of joint 6, so that joint is frozen for a position task).
name: ur5
kinematics:
  urdf: {example_robot_data: ur_description/urdf/ur5_robot.urdf, end_effector: tool0}
task: position
frozen: {6: 0.0}
