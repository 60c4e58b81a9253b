# yaml-language-server: $schema=../../../schemas/task.schema.json
# Table 2.8 of the thesis: the LWR line (ch2_lwr_line.yaml) with ACC, 95 % of
# the nominal velocity limits and 75 % of the nominal torque limits.
extends: ../ch2_lwr_line.yaml
name: ch2_lwr_torque_sweep_tau75
planner: {method: acc}
limits: {torque_scale: 0.75, velocity_scale: 0.95}
