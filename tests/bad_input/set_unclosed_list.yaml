# `--set` with a value that is not YAML.
files:
  t.yaml: {task: ch2_3r_line}
args: [plan, t.yaml, --set, "q0=[1, 1", --out, o]
exit: 2
message: "the value: malformed YAML"
