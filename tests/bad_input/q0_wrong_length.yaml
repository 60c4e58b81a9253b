# Handled before: q0 with one angle too many.
files:
  t.yaml: {task: ch2_3r_line, set: {q0: [0.1, 0.2, 0.3, 0.4]}}
args: [plan, t.yaml, --out, o]
exit: 2
message: "q0"
