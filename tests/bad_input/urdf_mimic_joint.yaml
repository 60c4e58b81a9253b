# A URDF whose last joint mimics another: not planned as if it were free.
files:
  chain.urdf: {chain: {joints: 3, mimic: true}}
  arm.yaml: "name: arm\nkinematics:\n  urdf:\n    file: chain.urdf\n    end_effector: l2\ntask: position\n"
args: [validate, arm.yaml]
exit: 2
message: "joint 3 ('j2') mimics joint 'j1': redopt does not model mimic joints"
