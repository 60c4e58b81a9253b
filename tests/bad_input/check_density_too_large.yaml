# `--set check.density=100000000`.
files:
  t.yaml: {task: ch2_3r_line}
args: [plan, t.yaml, --set, check.density=100000000, --out, o]
exit: 2
message: "field 'check.density'"
