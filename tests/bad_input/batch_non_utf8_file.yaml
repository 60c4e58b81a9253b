# One non-UTF-8 .yaml file among the tasks: a row of its own, the batch goes on.
files:
  tasks/ch2_3r_line.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
  tasks/latin1.yaml: {hex: "6e616d653a20636166e90a"}
args: [batch, tasks, --out, b]
exit: 3
message: "latin1 (input_error)"
