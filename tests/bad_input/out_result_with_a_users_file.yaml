# A result folder redopt wrote, to which the user added a file: not replaced.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
before: [[plan, t.yaml, --out, r], [write, r/mine.txt, "mine\n"]]
args: [plan, t.yaml, --out, r]
exit: 2
message: "files redopt did not write (mine.txt)"
