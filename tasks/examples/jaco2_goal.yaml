# yaml-language-server: $schema=../../schemas/task.schema.json
# Kinova Jaco 2 (robots/jaco2.yaml; pip install 'redopt[robots]'): the global
# minimum-time motion from rest at q0 to rest with the end effector at the
# end of jaco2_line, by direct collocation at its defaults (eq. 2.31).
#
#   redopt plan tasks/examples/jaco2_goal.yaml
name: jaco2_goal
description: Kinova Jaco 2 point to point, to the end of jaco2_line, by collocation
robot: jaco2
q0: [4.80, 2.92, 1.00, 4.19, 1.44]
goal: {position: [0.281839, -0.138900, 0.493437]}   # f(q0) + 0.2 m along [1.0, 0.5, 0.2]
planner: {method: collocation}
