# A line whose start and end are the same point.
files:
  t.yaml: {task: ch2_3r_line, set: {path.end: [0.0, 1.2071067811865475]}}
args: [plan, t.yaml, --out, o]
exit: 2
message: "field 'path' (line)"
