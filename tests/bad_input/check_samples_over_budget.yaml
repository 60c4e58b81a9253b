# A density allowed alone, but too many check samples with a fine path.
files:
  t.yaml: {task: ch2_3r_line}
args: [plan, t.yaml, --set, check.density=10000, --set, planner.ds=0.0001, --out, o]
exit: 2
message: "check samples; redopt's budget is at most 1e+07"
