# `--set simulation.ts=1e-9`: 9e8 simulation steps, refused before any allocation.
files:
  t.yaml: {task: ch3_3r_short}
args: [simulate, t.yaml, --set, simulation.ts=1e-9, --out, o]
exit: 2
message: "simulation steps; redopt's budget is at most 1e+06"
