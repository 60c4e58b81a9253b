# yaml-language-server: $schema=../../schemas/task.schema.json
# Unitree Z1 (robots/z1.yaml; pip install 'redopt[robots]'): the global
# minimum-time motion from rest at q0 to rest with the end effector at the
# end of z1_line, by direct collocation at its defaults (eq. 2.31).
#
#   redopt plan tasks/examples/z1_goal.yaml
name: z1_goal
description: Unitree Z1 point to point, to the end of z1_line, by collocation
robot: z1
q0: [0, 1.5, -1.0, -0.5, 0]
goal: {position: [0.406414, 0.141108, 0.426353]}   # f(q0) + 0.15 m along [0.3, 1.0, 0.2]
planner: {method: collocation}
