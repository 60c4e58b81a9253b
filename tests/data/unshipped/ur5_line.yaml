# A 0.25 m line for the UR5 of example-robot-data (not shipped): the default
# plan (the path optimum) against the two-step schemes, docs/reproduction.md.
name: ur5_line
robot: ../ur5.yaml
q0: [0, -1.2, 1.5, -1.9, -1.57]
path: {type: line, start: auto, direction: [0, 1, 0.3], length: 0.25}
