# Handled before: a joint range given upside down.
files:
  r.yaml: {robot: planar3r, set: {joints: [{position: [1, -1], velocity: 10, torque: 20}, {velocity: 10, torque: 20}, {velocity: 10, torque: 20}]}}
args: [validate, r.yaml]
exit: 2
message: "is inverted or empty"
