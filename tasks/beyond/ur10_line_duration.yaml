# yaml-language-server: $schema=../../schemas/task.schema.json
# Beyond the thesis (issue 17): the UR10 line of Table 2.4 (ch2_ur10_line.yaml),
# ACC, in a prescribed 0.6 s instead of the minimum 0.4353 s: the minimum-time
# motion slowed uniformly (topp.duration, docs/files.md).
#   redopt plan tasks/beyond/ur10_line_duration.yaml
extends: ../thesis/ch2_ur10_line.yaml
name: ur10_line_duration
topp: {duration: 0.6}
