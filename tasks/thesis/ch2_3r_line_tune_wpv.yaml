# yaml-language-server: $schema=../../schemas/task.schema.json
# The Table 2.1 task, tuned for WPV: its one parameter gamma.
#   redopt tune tasks/thesis/ch2_3r_line_tune_wpv.yaml
extends: ch2_3r_line.yaml
name: ch2_3r_line_tune_wpv
planner: {method: wpv}
tune:
  method: wpv
  objective: duration_s
  stages:
    - {planner.wpv.gamma: "0.05:2:0.05"}   # entrywise Q_gamma: gamma = 0 is singular
# The grid is searched on the 1001 step-1 samples (fast); best.yaml keeps it.
topp: {gridpoints: null}
