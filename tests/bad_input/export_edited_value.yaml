# A value of a result's CSV edited in place (same lines): the hash tells.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
before: [[plan, t.yaml, --out, r], [edit, r/phase.csv, "\n0,", "\n1,"]]
args: [export, r, --rate, "100"]
exit: 2
message: "phase.csv: has"
