# Collocation starts that reach a wall-time limit set in the task: `time_limit`, not `infeasible`.
files:
  t.yaml: {task: ch2_3r_ptp_task2, set: {collocation.max_wall_s: 0.05, collocation.starts: 1}}
args: [plan, t.yaml, --out, o]
exit: 3
message: "reached its time limit (collocation.max_cpu_s = 60 s of CPU time, collocation.max_wall_s = 0.05 s)"
summary: {o/summary.json: {status: time_limit}}
