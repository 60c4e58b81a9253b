# yaml-language-server: $schema=../../schemas/task.schema.json
# Table 2.2, task 2, of the thesis: global point-to-point minimum time (2.31)
# for the 3R planar arm by direct collocation, with torque (+-20 Nm) and
# velocity (+-10 rad/s) bounds, from rest at q0 to rest with the end effector
# at x_f (2.34). The method sections keep Table 2.3's parameters of the
# two-step methods, for the comparison procedure of Fig. 2.3. The thesis
# gives no joint ranges for this arm, so none are imposed.
#
#   redopt plan tasks/thesis/ch2_3r_ptp_task2.yaml
name: ch2_3r_ptp_task2
description: Table 2.2 task 2, 3R planar arm, point to point by collocation
robot: planar3r
q0: ["pi/4", "pi/4", "pi/4"]
goal: {position: [-0.4, 0.4]}
planner:
  method: collocation
  # For `redopt compare`'s two-step plans: the thesis's schemes as written
  # (no joint-range term, no damping fallback; docs/files.md).
  joint_ranges: {gain: 0}
  pgv: {delta: 0.1}
  wpv: {gamma: 1}
  acc: {gamma: 1, delta2: 0.8, delta1_max: 3500, D: 160, fallback_D: []}
collocation:
  transcription: hermite_simpson
  intervals: 40
  starts: 3
topp: {gridpoints: 4001}   # for the two-step plans of `redopt compare` on the traced path
limits: {torque: true, velocity: true, position: false}
