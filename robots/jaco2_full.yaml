# yaml-language-server: $schema=../schemas/robot.schema.json
# Kinova Jaco 2 (j2s6s200) from the example-robot-data package (pip install
# 'redopt[robots]'), all six joints active, for orientation tasks. For
# position tasks use jaco2, whose joint 6 is frozen.
name: jaco2_full
description: Kinova Jaco 2 j2s6s200 (example-robot-data URDF), all 6 joints, for orientation tasks
kinematics:
  urdf:
    example_robot_data: kinova_description/robots/kinova.urdf
    end_effector: j2s6s200_end_effector
gravity: [0, 0, -9.81]
task: position
