# yaml-language-server: $schema=../../schemas/task.schema.json
# xArm 7 (robots/xarm7.yaml; pip install 'redopt[robots]'): the global
# minimum-time motion from rest at q0 to rest with the TCP 0.2 m away (the
# end of xarm7_line), by direct collocation at its defaults (eq. 2.31).
#
#   redopt plan tasks/examples/xarm7_goal.yaml
name: xarm7_goal
description: xArm 7 point to point, the TCP to the end of xarm7_line, by collocation
robot: xarm7
q0: [0, -0.3, 0, 0.6, 0, 0.9]
goal: {position: [0.356032, 0.191569, 0.255765]}   # f(q0) + 0.2 m along (0, 1, -0.3)
planner: {method: collocation}
