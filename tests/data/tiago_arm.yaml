# The arm of PAL's TIAGo (example-robot-data, no hand), from the torso lift
# link to the tool link: 7 joints (6 for a position task), an arm the
# project does not ship.
name: tiago_arm
kinematics:
  urdf:
    example_robot_data: tiago_description/robots/tiago_no_hand.urdf
    base: torso_lift_link
    end_effector: arm_tool_link
task: position
frozen: {8: 0.0}   # arm_7_joint rolls the tool about its own axis: idle for a position task
