# A task's `output:` whose method subfolder holds a user's file.
files:
  t.yaml: {task: ch2_3r_line, set: {output: "results"}}
  results/acc/keep.txt: "keep me\n"
args: [plan, t.yaml]
exit: 2
message: "not a redopt result folder"
