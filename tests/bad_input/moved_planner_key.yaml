# Handled before: a scheme parameter at the planner level names its new home.
files:
  t.yaml: {task: ch2_3r_line}
args: [plan, t.yaml, --set, planner.gamma=0.5, --out, o]
exit: 2
message: "write 'planner.wpv.gamma' or 'planner.acc.gamma'"
