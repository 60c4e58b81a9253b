# yaml-language-server: $schema=../schemas/robot.schema.json
# UFACTORY xArm 7 from the example-robot-data package (pip install
# 'redopt[robots]'), all seven joints active: for orientation tasks (a pose,
# m = 6, leaves one degree of redundancy; a tool axis, m = 5, two). For
# position tasks use xarm7, whose joint 7 is frozen.
name: xarm7_full
description: UFACTORY xArm 7 (example-robot-data URDF), all 7 joints, for orientation tasks
kinematics:
  urdf:
    example_robot_data: xarm_description/urdf/xarm7.urdf
    end_effector: link_eef
gravity: [0, 0, -9.81]
task: position
