# `schema --out` over a result's summary.json.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
before: [[plan, t.yaml, --out, r]]
args: [schema, task, --out, r/summary.json, --force]
exit: 2
message: "may not go into a result folder"
