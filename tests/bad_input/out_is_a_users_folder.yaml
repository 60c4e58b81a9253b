# `--out` naming a folder of the user's that redopt did not write.
files:
  t.yaml: {task: ch2_3r_line}
  mine/data.csv: "1,2,3\n"
args: [plan, t.yaml, --out, mine]
exit: 2
message: "not a redopt result folder"
