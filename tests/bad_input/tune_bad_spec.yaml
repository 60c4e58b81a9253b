# Handled before: a grid SPEC with a zero step.
files:
  t.yaml: {task: ch2_3r_line}
args: [tune, t.yaml, -m, pgv, --grid, "planner.pgv.delta=0:1:0", --out, o]
exit: 2
message: "the step must be non-zero"
