# Handled before: a task file that does not exist.
args: [plan, nowhere.yaml]
exit: 2
message: "nowhere.yaml: no such file"
