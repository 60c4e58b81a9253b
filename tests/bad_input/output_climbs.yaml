# A task file's `output:` that climbs out with '..'.
files:
  t.yaml: {task: ch2_3r_line, set: {output: "results/../../elsewhere"}}
args: [validate, t.yaml]
exit: 2
message: "climbs out of the task file's folder"
