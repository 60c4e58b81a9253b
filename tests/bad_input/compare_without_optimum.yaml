# A compare whose collocation fails: no empty figures, no matplotlib warnings.
files:
  t.yaml: {task: ch2_3r_ptp_task2, set: {collocation.max_wall_s: 0.05, collocation.starts: 1}}
args: [compare, t.yaml, --out, c, --plot]
exit: 3
message: "start 1: Maximum_WallTime_Exceeded"
absent: [c/phase_compare.png, c/speed_compare.png]
not_in_output: [Warning, "start 0"]
