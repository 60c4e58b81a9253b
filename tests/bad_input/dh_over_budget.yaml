# A DH table of 70 joints: over the model budget (a 200-row table took 0.9 GB to validate).
anchors:
  - &row {a: 0.01, alpha: 0, d: 0}
  - &link {rod: {length: 0.01, mass: 0.01}}
  - &joint {position: [-3, 3], velocity: 10, torque: 20}
files:
  arm.yaml: {robot: planar3r, set: {name: long, kinematics.dh: [*row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row, *row], links: [*link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link, *link], joints: [*joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint, *joint]}}
args: [validate, arm.yaml]
exit: 2
message: "the DH table has 70 joints; redopt builds models of up to 64 joints"
