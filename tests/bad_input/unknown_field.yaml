# Handled before: a misspelt field.
files:
  t.yaml: {task: ch2_3r_line, set: {planer: {method: acc}}}
args: [plan, t.yaml, --out, o]
exit: 2
message: "field 'planer'"
