# The same cut-off joint path, read by track: no tracking files are written.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
before: [[plan, t.yaml, --out, r], [truncate, r/joint_path.csv, 20011]]
args: [track, r]
exit: 2
message: "the result was cut off or edited; run `redopt plan` on its task again"
