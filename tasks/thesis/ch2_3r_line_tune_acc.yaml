# yaml-language-server: $schema=../../schemas/task.schema.json
# The Table 2.1 task, tuned for ACC as in §2.4: gamma x D first, then
# delta2 x delta1_max with the best gamma and D fixed.
#   redopt tune tasks/thesis/ch2_3r_line_tune_acc.yaml
extends: ch2_3r_line.yaml
name: ch2_3r_line_tune_acc
planner: {method: acc}
tune:
  method: acc
  objective: duration_s
  stages:
    - {planner.acc.gamma: "0.1:2:0.1", planner.acc.D: [0, 0.25, 0.5, 1, 2, 5]}
    - {planner.acc.delta2: "0.05:1:0.05", planner.acc.delta1_max: "log:10:100000:9"}
# The grid is searched on the 1001 step-1 samples (fast); best.yaml keeps it.
topp: {gridpoints: null}
