# Handled before: two task files that extend each other.
files:
  a.yaml: "extends: b.yaml\nname: a\n"
  b.yaml: "extends: a.yaml\nname: b\n"
args: [plan, a.yaml]
exit: 2
message: "field 'extends' makes a cycle"
