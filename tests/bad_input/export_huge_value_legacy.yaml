# A 1e308 in an unrecorded result's CSV: an error, and no numpy warning beside it.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
before:
  - [plan, t.yaml, --out, r]
  - [write, r/.redopt-result.json, '{"files": ["joint_path.csv", "phase.csv", "summary.json", "trajectory.csv"]}']
  - [edit, r/joint_path.csv, "\n0.001,", "\n1e308,"]
args: [export, r, --rate, "100"]
exit: 2
message: "column s falls from 1e+308 (row 3) to 0.002 (row 4)"
not_in_output: [Warning, warning]
