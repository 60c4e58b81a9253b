# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Beyond the thesis (issue 17, item 4): the Fig. 3.4 preview sweep's task
# (ch3_3r_long.yaml) with the window of MBP and MBPD chosen at each step from
# the local null-space dynamics (redopt.control.window): T_k = 1 / rho.
#   redopt simulate tasks/beyond/ch3_3r_long_adaptive.yaml --compare --plot
extends: ../thesis/ch3_3r_long.yaml
name: ch3_3r_long_adaptive
simulation:
  method: mbp
  # preview_steps: null drops the base file's fixed window.
  mbp: {window: null_space, preview_steps: null}
  mbpd: {window: null_space, preview_steps: null, D: 10, D_next: 10, target: momentum}
