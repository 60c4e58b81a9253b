# A frozen joint held outside its range.
files:
  chain.urdf: {chain: {joints: 3}}
  arm.yaml: "name: arm\nkinematics:\n  urdf:\n    file: chain.urdf\n    end_effector: l2\ntask: position\nfrozen: {3: 5.0}\n"
args: [validate, arm.yaml]
exit: 2
message: "frozen joint 3 ('j2') is held at 5, outside its range [-3, 3]"
