# plan --optimum with a folder that is not a path optimum's: refused before planning.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
  o/summary.json: '{"task": "ch2_3r_line", "method": "acc", "status": "ok", "duration_s": 0.38}'
args: [plan, t.yaml, --optimum, o, --out, p]
exit: 2
message: "--optimum takes a path optimum that passed its check"
absent: [p]
