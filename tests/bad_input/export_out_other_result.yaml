# `export --out` into another result folder: refused, --force or not.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
before: [[plan, t.yaml, --out, r], [plan, t.yaml, --out, other]]
args: [export, r, --rate, "100", --out, other/summary.json, --force]
exit: 2
message: "may not go into another result"
