# Collocation starts that reach IPOPT's wall-time limit: `time_limit`, not `infeasible`.
files:
  t.yaml: {task: ch2_3r_ptp_task2, set: {collocation.max_wall_s: 0.05, collocation.starts: 1}}
args: [plan, t.yaml, --out, o]
exit: 3
message: "reached the wall-time limit"
summary: {o/summary.json: {status: time_limit}}
