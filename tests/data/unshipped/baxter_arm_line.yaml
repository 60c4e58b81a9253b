# A 0.2 m line for Baxter's left arm (not shipped).
name: baxter_arm_line
robot: ../baxter_left_arm.yaml
q0: [0, 0.3, 0, 2.0, 0, 0.8]
path: {type: line, start: auto, direction: [0, 1, 0.3], length: 0.2}
