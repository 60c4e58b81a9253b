# `timing: {a_max: 1e-300}`: a motion of 1e150 s.
files:
  t.yaml: {task: ch3_3r_short, set: {timing: {a_max: 1.0e-300}}}
args: [simulate, t.yaml, --out, o]
exit: 2
message: "simulation steps"
