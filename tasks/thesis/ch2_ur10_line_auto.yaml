# yaml-language-server: $schema=../../schemas/task.schema.json
# ch2_ur10_line with q0 found by the search of eq. (2.29), seeded at q0(a).
extends: ch2_ur10_line.yaml
name: ch2_ur10_line_auto
q0: {auto: {seed: [0.87, -0.28, -1.29, -2.05, -2.49], gamma: 0.2, delta1: 10000}}
