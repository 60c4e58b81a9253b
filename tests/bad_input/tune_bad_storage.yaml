# A storage URL Optuna cannot open: exit 2 before the tune folder (and its lock) exists.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
args: [tune, t.yaml, --grid, "planner.pgv.delta=0:0.01:0.005", --sampler, random, --trials, "2", --storage, "nosuch://x", --out, tuned]
exit: 2
message: "cannot open an Optuna study storage there"
