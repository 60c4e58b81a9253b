# Handled before: `--set` without a value.
files:
  t.yaml: {task: ch2_3r_line}
args: [plan, t.yaml, --set, planner.ds, --out, o]
exit: 2
message: "expected KEY=VALUE"
