# The left arm of the Talos humanoid (example-robot-data's tree URDF), from
# the torso to the gripper: 7 joints, an arm the project does not ship.
name: talos_left_arm
kinematics:
  urdf:
    example_robot_data: talos_data/robots/talos_reduced.urdf
    base: torso_2_link
    end_effector: gripper_left_base_link
task: position
