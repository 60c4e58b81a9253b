# A spline CSV with an inf: the file, line and column are named (not scipy's words).
files:
  points.csv: "x,y\n1.2,0.5\ninf,0.4\n1.0,0.3\n"
  t.yaml: {task: ch2_3r_line, set: {path: {type: spline, csv: "{tmp}/points.csv"}}}
args: [validate, t.yaml]
exit: 2
message: "points.csv: line 3, column 1 is 'inf'; expected a finite coordinate"
