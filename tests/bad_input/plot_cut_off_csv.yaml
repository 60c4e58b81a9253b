# `redopt plot` on a result folder whose trajectory.csv was cut off.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
before: [[plan, t.yaml, --out, r], [truncate, r/trajectory.csv, 20000]]
args: [plot, r]
exit: 2
message: "trajectory.csv: has 97 lines (20000 bytes), the manifest says 1001"
