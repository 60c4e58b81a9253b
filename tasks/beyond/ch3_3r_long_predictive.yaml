# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Beyond the thesis (issue 17, item 4): the Fig. 3.4 preview sweep's task
# (ch3_3r_long.yaml) with the window of MBP and MBPD
# chosen online by simulating the scheme's model ahead (window: predictive,
# redopt.control.window): every 100 periods, among the sweep's windows 1, 10,
# 100, 500, 900 and 1000 Ts.
#   redopt simulate tasks/beyond/ch3_3r_long_predictive.yaml --compare --plot
extends: ../thesis/ch3_3r_long.yaml
name: ch3_3r_long_predictive
simulation:
  method: mbp
  # preview_steps: null drops the base file's fixed window.
  mbp: {window: predictive, preview_steps: null}
  mbpd: {window: predictive, preview_steps: null, D: 10, D_next: 10, target: momentum}
