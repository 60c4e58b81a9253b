# `--out` naming the folder that holds the task file and the user's notes.
files:
  d/t.yaml: {task: ch2_3r_line}
  d/notes.txt: "my notes\n"
args: [plan, d/t.yaml, --out, d]
exit: 2
message: "an input of this run"
