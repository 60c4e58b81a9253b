# Handled before: `--method` naming no scheme.
files:
  t.yaml: {task: ch2_3r_line}
args: [plan, t.yaml, --method, fastest, --out, o]
exit: 2
message: "field 'planner.method' = 'fastest' (set on the command line)"
