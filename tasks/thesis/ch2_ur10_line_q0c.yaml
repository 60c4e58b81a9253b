# yaml-language-server: $schema=../../schemas/task.schema.json
# ch2_ur10_line from q0(c) of Table 2.4 (f(q0(c)) is 4.3 mm from x(0)).
extends: ch2_ur10_line.yaml
name: ch2_ur10_line_q0c
q0: [0.62, -0.28, -1.34, -2.17, -0.76]
