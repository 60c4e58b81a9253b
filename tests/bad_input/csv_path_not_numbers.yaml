# A CSV path whose rows are not numbers: the line is named, its contents are not quoted.
files:
  points.csv: "x,y\n1.2,0.5\nsecret,text\n"
  t.yaml: {task: ch2_3r_line, set: {path: {type: spline, csv: "{tmp}/points.csv"}}}
args: [plan, t.yaml, --out, o]
exit: 2
message: "line 3 is not a row of numbers"
not_in_output: [secret]
