# `batch --expect` with an entry for a task that does not exist: a regression.
files:
  tasks/ch2_3r_line.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
  tasks/expected.json: '{"ch2_3r_line": {"status": "ok"}, "renamed": {"status": "ok"}}'
args: [batch, tasks, --expect, tasks/expected.json, --out, b]
exit: 1
message: "renamed: expected, but there is no task file"
