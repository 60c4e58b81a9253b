# Chapter 3, §3.5, KUKA LWR IV (joint 7 frozen, n = 6, m = 3) along a circle
# of radius R = 0.2 m (arc 1.256 m) with a trapezoidal speed profile,
# v_max = a_max = 0.2 (t_f = 7.28 s), Ts = 10 ms, Kp = 300 I, Kd = 50 I,
# omega_k = omega_k+1 = 1, T = Ts, D_k = 5 I (MTND, MBPD), D_k+1 = I (MBPD)
# (Table 3.3, Figs. 3.14-3.16).
# Not in the thesis, chosen here: the circle in the xz plane centred at the
# Chapter 2 LWR ellipse's centre, (0.002257, 0.597941, 0.201614) m, starting
# at centre + (0.2, 0, 0) m, and q0 on that start: the Chapter 2 ellipse's
# start configuration (the same point).
#
#   redopt simulate tasks/thesis/ch3_lwr_circle.yaml --compare
name: ch3_lwr_circle
description: Chapter 3, LWR IV circle R = 0.2 m in 7.28 s (Table 3.3)
robot: lwr4
q0: [1.15, -0.54, 0.1, 1.470001, -0.3, 0.76]
path:
  type: circle
  centre: [0.002257, 0.597941, 0.201614]
  radius: 0.2
  axes: [[1, 0, 0], [0, 0, 1]]
  start_angle: 0
  sweep: "2*pi"
timing: {v_max: 0.2, a_max: 0.2}
simulation:
  method: mbp
  ts: 0.01
  integrator: kinematic
  kp: 300
  kd: 50
  mtnd: {D: 5}
  mbp: {preview_steps: 1}
  mbpd: {preview_steps: 1, D: 5, D_next: 1}
output: results/ch3_lwr_circle
