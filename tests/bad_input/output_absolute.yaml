# A task file's absolute `output:` (it created /etc/acc when run as root).
files:
  t.yaml: {task: ch2_3r_line, set: {output: /etc}}
args: [plan, t.yaml]
exit: 2
message: "field 'output' = '/etc': '/etc' is not a relative folder"
