# yaml-language-server: $schema=../../schemas/task.schema.json
# ch2_lwr_line from q0(b) of Table 2.6.
extends: ch2_lwr_line.yaml
name: ch2_lwr_line_q0b
q0: [-0.34, 1.94, 0.16, 1.71, 1.20, -0.43]
