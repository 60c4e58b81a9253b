# A URDF link of negative mass.
files:
  chain.urdf: {chain: {joints: 3, mass: -1}}
  arm.yaml: "name: arm\nkinematics:\n  urdf:\n    file: chain.urdf\n    end_effector: l2\ntask: position\n"
args: [validate, arm.yaml]
exit: 2
message: "link 'l0' has mass -1 kg; a mass cannot be negative"
