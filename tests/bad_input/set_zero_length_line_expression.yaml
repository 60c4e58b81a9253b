# `--set 'path.end=[0, "(1 + sqrt(2))/2"]'`: the end is the start, a zero-length line.
files:
  t.yaml: {task: ch2_3r_line}
args: [plan, t.yaml, --set, 'path.end=[0, "(1 + sqrt(2))/2"]', --out, o]
exit: 2
message: "a line needs distinct start and end points"
