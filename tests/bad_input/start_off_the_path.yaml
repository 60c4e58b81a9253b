# Handled before: q0 puts the end effector far from the path's start.
files:
  t.yaml: {task: ch2_3r_line, set: {q0: [0.0, 0.0, 0.0]}}
args: [plan, t.yaml, --out, o]
exit: 2
message: "the path starts at x(0)"
