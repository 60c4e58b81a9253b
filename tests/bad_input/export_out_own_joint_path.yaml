# `export --out` naming the joint path it reads.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
before: [[plan, t.yaml, --out, r]]
args: [export, r, --rate, "100", --out, r/joint_path.csv]
exit: 2
message: "is an input of this `redopt export`"
