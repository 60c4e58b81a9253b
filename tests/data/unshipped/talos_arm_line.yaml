# A 0.2 m line for the left arm of the Talos humanoid (7 joints, not shipped).
name: talos_arm_line
robot: ../talos_left_arm.yaml
q0: [-0.3, 0.4, 0, -1.6, 0.3, 0, 0]
path: {type: line, start: auto, direction: [0, 1, 0.2], length: 0.2}
