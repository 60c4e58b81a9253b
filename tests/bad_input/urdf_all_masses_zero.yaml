# A URDF whose links all have zero mass: said so, not "Jacobian loses rank".
files:
  chain.urdf: {chain: {joints: 3, mass: 0}}
  arm.yaml: "name: arm\nkinematics:\n  urdf:\n    file: chain.urdf\n    end_effector: l2\ntask: position\n"
args: [validate, arm.yaml]
exit: 2
message: "every link's mass is zero (or missing)"
