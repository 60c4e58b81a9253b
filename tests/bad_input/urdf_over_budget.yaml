# A 200-joint URDF chain: refused before Pinocchio builds anything (it took 1.7 GB).
files:
  chain.urdf: {chain: {joints: 200}}
  arm.yaml: "name: arm\nkinematics:\n  urdf:\n    file: chain.urdf\n    end_effector: l199\ntask: position\n"
args: [validate, arm.yaml]
exit: 2
message: "redopt builds models of up to 64 joints"
