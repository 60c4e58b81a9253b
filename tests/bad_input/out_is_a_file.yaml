# `--out FILE`: a file is not turned into a folder.
files:
  t.yaml: {task: ch2_3r_line}
  f: "a file\n"
args: [plan, t.yaml, --out, f]
exit: 2
message: "is a file; expected a folder"
