# A result without file records (redopt before 0.8) holding a nan: the reader names the row.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
before:
  - [plan, t.yaml, --out, r]
  - [write, r/.redopt-result.json, '{"files": ["joint_path.csv", "phase.csv", "summary.json", "trajectory.csv"]}']
  - [edit, r/joint_path.csv, "\n0.001,", "\nnan,"]
args: [export, r, --rate, "100"]
exit: 2
message: "joint_path.csv: row 3, column s is nan, not a finite number"
