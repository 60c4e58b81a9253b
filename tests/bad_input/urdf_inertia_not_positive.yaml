# A URDF inertia with a negative principal moment.
files:
  chain.urdf: {chain: {joints: 3, ixy: 0.5}}
  arm.yaml: "name: arm\nkinematics:\n  urdf:\n    file: chain.urdf\n    end_effector: l2\ntask: position\n"
args: [validate, arm.yaml]
exit: 2
message: "has an inertia matrix with a negative principal moment"
