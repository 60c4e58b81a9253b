# yaml-language-server: $schema=../../schemas/task.schema.json
# ch2_ur10_line from q0(b) of Table 2.4 (f(q0(b)) is 8.4 mm from x(0); the
# planner closes the gap with minimum-norm steps, see start_tolerance_m).
extends: ch2_ur10_line.yaml
name: ch2_ur10_line_q0b
q0: [0.67, -1.26, 0.41, -4.69, -5.18]
