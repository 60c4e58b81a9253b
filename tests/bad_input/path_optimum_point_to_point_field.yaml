# The path optimum (collocation on a path task) given a point-to-point field.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: collocation, collocation.starts: 2}}
args: [plan, t.yaml, --out, p]
exit: 2
message: "field 'collocation.starts' applies to a point-to-point task"
absent: [p]
