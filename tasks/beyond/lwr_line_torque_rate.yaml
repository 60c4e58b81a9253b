# yaml-language-server: $schema=../../schemas/task.schema.json
# Beyond the thesis (issue 17): Table 2.8's set-up (the LWR line, ACC, 95 % of
# the nominal torque and velocity limits) with a bound on every joint's torque
# rate |dtau_i/dt|, the constraint the remark after Table 2.8 suggests. Step 2
# becomes a third-order motion (redopt.timing.torque_rate).
extends: ../thesis/ch2_lwr_torque_sweep/tau95.yaml
name: lwr_line_torque_rate
description: Table 2.8's LWR line (95 % limits) with |dtau/dt| <= 1000 Nm/s
limits: {torque_scale: 0.95, velocity_scale: 0.95, torque_rate: 1000}
