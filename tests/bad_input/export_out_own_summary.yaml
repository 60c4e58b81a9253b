# `export --out` naming the result's own summary.json: its input, refused even with --force.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
before: [[plan, t.yaml, --out, r]]
args: [export, r, --rate, "100", --out, r/summary.json, --force]
exit: 2
message: "is an input of this `redopt export`"
