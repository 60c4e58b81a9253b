# yaml-language-server: $schema=../../schemas/task.schema.json
# ch2_lwr_line from q0(c) of Table 2.6.
extends: ch2_lwr_line.yaml
name: ch2_lwr_line_q0c
q0: [-0.72, 1.94, -0.08, 1.73, 1.60, 0.51]
