# yaml-language-server: $schema=../../schemas/task.schema.json
# Beyond the thesis (issue 17): the UR10 line of Table 2.4 (ch2_ur10_line.yaml),
# ACC, with a 1.5 m/s bound on the speed of the flange centre.
#   redopt plan tasks/beyond/ur10_line_path_speed.yaml
extends: ../thesis/ch2_ur10_line.yaml
name: ur10_line_path_speed
limits: {path_speed: 1.5}
