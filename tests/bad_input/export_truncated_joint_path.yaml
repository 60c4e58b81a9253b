# A result's joint_path.csv cut off mid-row: export refuses it, naming the file.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
before: [[plan, t.yaml, --out, r], [truncate, r/joint_path.csv, 20011]]
args: [export, r, --rate, "100"]
exit: 2
message: "joint_path.csv: has 268 lines (20011 bytes), the manifest says 1002"
