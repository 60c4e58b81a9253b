# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Chapter 3, §3.5, UR10 (joint 6 frozen, n = 5, m = 3) along a half circle of
# radius R = 0.6 m (arc 1.885 m) with a trapezoidal speed profile,
# v_max = a_max = 0.2 (t_f = 10.425 s, the thesis's 10.4 s), Ts = 10 ms,
# omega_k = omega_k+1 = 1, T = 50 Ts for MBP and MBPD, D_k = 10 I for MTND,
# D_k = D_k+1 = I for MBPD (Table 3.1, Figs. 3.5-3.9).
# Not in the thesis, chosen here: the half circle lies in the horizontal plane
# z = 0.4 m, centred on the base axis at (0, 0, 0.4) m, from (0.6, 0, 0.4) m
# through (0, 0.6, 0.4) m to (-0.6, 0, 0.4) m (the thesis gives R alone; a
# circle about the base axis is the one joint 1 alone could trace, and its
# gravity torque stays constant along it, as Fig. 3.8's flat torque norms
# suggest; issue 27); the start is at rest in MTN's equilibrium,
# (I - J+ J) M g = 0, nearest the seed below, where the linearized closed
# loop is stable; the update is semi-implicit (see ch3_lwr_line.yaml); the
# task gains are the LWR's, Kp = 300 I and Kd = 50 I (the thesis gives none
# for the UR10).
#
#   redopt simulate tasks/thesis/ch3_ur10_halfcircle.yaml --compare
name: ch3_ur10_halfcircle
description: Chapter 3, UR10 half circle R = 0.6 m in 10.4 s (Table 3.1)
robot: ur10
q0: {auto: rest_equilibrium, seed: [-0.264, 0.772, -2.075, -2.58, -1.649]}
path:
  type: arc
  centre: [0, 0, 0.4]
  radius: 0.6
  axes: [[1, 0, 0], [0, 1, 0]]
  start_angle: 0
  sweep: pi
timing: {v_max: 0.2, a_max: 0.2}
simulation:
  method: mbp
  ts: 0.01
  integrator: semi_implicit
  kp: 300
  kd: 50
  mtnd: {D: 10, target: momentum}
  mbp: {preview_steps: 50}
  mbpd: {preview_steps: 50, D: 1, D_next: 1, target: momentum}
