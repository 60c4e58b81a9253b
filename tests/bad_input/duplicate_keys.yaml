# A key given twice in a task file.
files:
  t.yaml: "name: a\nq0: [0, 1, 2]\nname: b\n"
args: [validate, t.yaml]
exit: 2
message: "key 'name' appears twice, at lines 1 and 3"
