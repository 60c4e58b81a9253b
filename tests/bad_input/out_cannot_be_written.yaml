# `--out` where nothing can be written (the read-only case is tests/test_folders.py).
files:
  t.yaml: {task: ch2_3r_line}
args: [plan, t.yaml, --out, /sys/redopt-results]
exit: 2
message: "cannot write the results there"
