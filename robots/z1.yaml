# yaml-language-server: $schema=../schemas/robot.schema.json
# Unitree Z1 from the example-robot-data package (pip install
# 'redopt[robots]'): kinematics, inertias and limits from its URDF. The task
# point is the gripper frame, on the axis of joint 6 (the wrist roll): for a
# position task that joint and the gripper joint are frozen (n = 5, m = 3).
# For orientation tasks use z1_full.
name: z1
description: Unitree Z1 (example-robot-data URDF), gripper position, joints 6 and 7 frozen
kinematics:
  urdf:
    example_robot_data: z1_description/urdf/z1.urdf
    end_effector: gripperStator
gravity: [0, 0, -9.81]
task: position
frozen: {6: 0.0, 7: 0.0}
