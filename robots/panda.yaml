# yaml-language-server: $schema=../schemas/robot.schema.json
# Franka Emika Panda from the example-robot-data package (pip install
# example-robot-data, or pip install 'redopt[robots]'): kinematics, inertias
# and limits all come from its URDF. The task point is the hand's TCP. It
# lies on the axis of joint 7, which is frozen like the two finger joints
# (n = 6, m = 3).
name: panda
description: Franka Emika Panda (example-robot-data URDF), TCP position, joints 7-9 frozen
kinematics:
  urdf:
    example_robot_data: panda_description/urdf/panda.urdf
    end_effector: panda_hand_tcp
gravity: [0, 0, -9.81]
task: position
frozen: {7: 0.0, 8: 0.0, 9: 0.0}
