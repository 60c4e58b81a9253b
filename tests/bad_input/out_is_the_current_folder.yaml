# `--out .` in a folder with the user's files: refused, and no stray folder left.
files:
  t.yaml: {task: ch2_3r_line}
  notes.txt: "x\n"
args: [plan, t.yaml, --out, .]
exit: 2
message: "an input of this run"
