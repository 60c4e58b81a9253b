# `batch --expect` when an expected task file has become malformed: a regression.
files:
  tasks/ch2_3r_line.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
  tasks/ch3_3r_short.yaml: "name: ch3_3r_short\nq0: [0, 1\n"
  tasks/expected.json: '{"ch2_3r_line": {"status": "ok"}, "ch3_3r_short": {"status": "ok"}}'
args: [batch, tasks, --expect, tasks/expected.json, --out, b]
exit: 1
message: "ch3_3r_short: status input_error (expected ok)"
