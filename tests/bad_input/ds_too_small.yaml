# `--set planner.ds=1e-9`: 1e9 path samples, refused before any allocation.
files:
  t.yaml: {task: ch2_3r_line}
args: [plan, t.yaml, --set, planner.ds=1e-9, --out, o]
exit: 2
message: "makes 1e+09 path samples"
