# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Beyond the thesis (issue 17, item 4): the UR10 half circle of Table 3.1
# (ch3_ur10_halfcircle.yaml) with the window of MBP and MBPD chosen at each
# step from the local null-space dynamics (redopt.control.window).
#   redopt simulate tasks/beyond/ch3_ur10_halfcircle_adaptive.yaml --compare --plot
extends: ../thesis/ch3_ur10_halfcircle.yaml
name: ch3_ur10_halfcircle_adaptive
simulation:
  method: mbp
  # preview_steps: null drops the base file's fixed window.
  mbp: {window: null_space, preview_steps: null}
  mbpd: {window: null_space, preview_steps: null, D: 1, D_next: 1, target: momentum}
