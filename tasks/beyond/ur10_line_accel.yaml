# yaml-language-server: $schema=../../schemas/task.schema.json
# Beyond the thesis (issue 17): the UR10 line of Table 2.4 (ch2_ur10_line.yaml),
# ACC, with joint acceleration limits (robots/ur10.yaml, illustrative: 15 and 25 rad/s^2).
#   redopt plan tasks/beyond/ur10_line_accel.yaml
extends: ../thesis/ch2_ur10_line.yaml
name: ur10_line_accel
limits: {acceleration: true}
