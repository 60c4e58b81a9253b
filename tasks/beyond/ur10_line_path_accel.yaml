# yaml-language-server: $schema=../../schemas/task.schema.json
# Beyond the thesis (issue 17): the UR10 line of Table 2.4 (ch2_ur10_line.yaml),
# ACC, with a 10 m/s^2 bound on the acceleration of the flange centre.
#   redopt plan tasks/beyond/ur10_line_path_accel.yaml
extends: ../thesis/ch2_ur10_line.yaml
name: ur10_line_path_accel
limits: {path_acceleration: 10}
