# Handled before: a robot that is neither a file nor a shipped name.
files:
  t.yaml: {task: ch2_3r_line, set: {robot: kuka_kr1000}}
args: [plan, t.yaml, --out, o]
exit: 2
message: "no shipped robot of that name"
