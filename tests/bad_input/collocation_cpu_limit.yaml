# Collocation starts that reach IPOPT's CPU-time limit (the default kind): `time_limit`.
files:
  t.yaml: {task: ch2_3r_ptp_task2, set: {collocation.max_cpu_s: 0.05, collocation.starts: 1}}
args: [plan, t.yaml, --out, o]
exit: 3
message: "reached its time limit (collocation.max_cpu_s = 0.05 s of CPU time)"
summary: {o/summary.json: {status: time_limit}}
