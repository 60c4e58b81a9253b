# A system file given as a robot's URDF: the parser's error, not the file's contents.
files:
  r.yaml: |
    name: bad
    kinematics:
      urdf: {file: /etc/passwd, end_effector: tool}
    task: position
    joints: [{torque: 10, velocity: 1}]
args: [validate, r.yaml]
exit: 2
message: "is not a valid URDF model"
not_in_output: ["root:", "Error:"]
