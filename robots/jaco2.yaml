# yaml-language-server: $schema=../schemas/robot.schema.json
# Kinova Jaco 2 (j2s6s200) from the example-robot-data package (pip install
# 'redopt[robots]'): kinematics, inertias and limits from its URDF. Joints 1,
# 4 and 6 are continuous (no range). The task point is the end-effector
# frame, on the axis of joint 6: for a position task that joint is frozen
# (n = 5, m = 3). For orientation tasks use jaco2_full.
name: jaco2
description: Kinova Jaco 2 j2s6s200 (example-robot-data URDF), TCP position, joint 6 frozen
kinematics:
  urdf:
    example_robot_data: kinova_description/robots/kinova.urdf
    end_effector: j2s6s200_end_effector
gravity: [0, 0, -9.81]
task: position
frozen: {6: 0.0}
