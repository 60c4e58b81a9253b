# yaml-language-server: $schema=../../schemas/task.schema.json
# Kinova Jaco 2 (robots/jaco2.yaml; pip install 'redopt[robots]'): the
# end effector on a 0.2 m line from its position at a bent working pose, at
# the defaults. Joints 1 and 4 are continuous: they have no range to keep.
#
#   redopt plan tasks/examples/jaco2_line.yaml -m pgv|wpv|acc
name: jaco2_line
description: Jaco 2 end effector on a 0.2 m line from f(q0), defaults of every scheme
robot: jaco2
q0: [4.80, 2.92, 1.00, 4.19, 1.44]
path: {type: line, start: auto, direction: [1, 0.5, 0.2], length: 0.2}
