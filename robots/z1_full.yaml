# yaml-language-server: $schema=../schemas/robot.schema.json
# Unitree Z1 from the example-robot-data package (pip install
# 'redopt[robots]'), its six arm joints active (the gripper joint frozen), for
# orientation tasks. For position tasks use z1.
name: z1_full
description: Unitree Z1 (example-robot-data URDF), 6 arm joints, for orientation tasks
kinematics:
  urdf:
    example_robot_data: z1_description/urdf/z1.urdf
    end_effector: gripperStator
gravity: [0, 0, -9.81]
task: position
frozen: {7: 0.0}
