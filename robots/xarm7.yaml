# yaml-language-server: $schema=../schemas/robot.schema.json
# UFACTORY xArm 7 from the example-robot-data package (pip install
# 'redopt[robots]'): kinematics, inertias and limits all come from its URDF.
# The task point is link_eef, on the axis of joint 7: for a position task
# that joint cannot move the point, so it is frozen (n = 6, m = 3). For
# orientation tasks use xarm7_full (all seven joints).
name: xarm7
description: UFACTORY xArm 7 (example-robot-data URDF), TCP position, joint 7 frozen
kinematics:
  urdf:
    example_robot_data: xarm_description/urdf/xarm7.urdf
    end_effector: link_eef
gravity: [0, 0, -9.81]
task: position
frozen: {7: 0.0}
