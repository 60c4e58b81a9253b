# yaml-language-server: $schema=../../schemas/task.schema.json
# A joint-goal example of eq. (2.35): the 3R arm from rest at
# q0 = (pi/4, pi/4, pi/4) to rest at q_f = (pi/2, -pi/4, pi/2) rad, with
# torque (+-20 Nm) and velocity (+-10 rad/s) bounds (the set-up of the
# thesis's Fig. 2.12 does not print q_f; this one is ours). With a
# joint goal, the two-step methods of `redopt compare` may end in another
# configuration on the same Cartesian path, and so beat the "optimum".
#
#   redopt plan tasks/thesis/ch2_3r_ptp_joint_goal.yaml
#   redopt compare tasks/thesis/ch2_3r_ptp_joint_goal.yaml
name: ch2_3r_ptp_joint_goal
description: 3R planar arm, point to point to a joint goal (2.35), by collocation
robot: planar3r
q0: ["pi/4", "pi/4", "pi/4"]
goal: {q: ["pi/2", "-pi/4", "pi/2"]}
planner:
  method: collocation
  # For `redopt compare`'s two-step plans: the thesis's schemes as written
  # (no joint-range term, no damping fallback; docs/files.md).
  joint_ranges: {gain: 0}
  pgv: {delta: 0}
  wpv: {gamma: 1}
  acc: {gamma: 1, delta2: 0.1, delta1_max: 100, D: 1, fallback_D: []}
collocation:
  transcription: hermite_simpson
  intervals: 40
  starts: 1
topp: {gridpoints: 4001}   # for the two-step plans of `redopt compare` on the traced path
limits: {torque: true, velocity: true, position: false}
