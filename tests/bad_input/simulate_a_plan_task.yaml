# Handled before: `redopt simulate` on a planning task.
files:
  t.yaml: {task: ch2_3r_line}
args: [simulate, t.yaml, --out, o]
exit: 2
message: "simulation"
