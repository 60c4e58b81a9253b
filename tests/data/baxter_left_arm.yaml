# The left arm of Rethink's Baxter (example-robot-data), from the torso to
# the left gripper base: 7 joints, an arm the project does not ship (the
# grippers' mimic finger joints frozen).
name: baxter_left_arm
kinematics:
  urdf:
    example_robot_data: baxter_description/urdf/baxter.urdf
    base: torso
    end_effector: left_gripper_base_link
task: position
frozen: {8: 0.0, 10: 0.0, 19: 0.0}   # left_w2 rolls the gripper about its own axis; 10, 19 mimic fingers
