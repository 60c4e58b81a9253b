# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Chapter 3, §3.5, KUKA LWR IV (joint 7 frozen, n = 6, m = 3) along a 0.5 m
# line with a trapezoidal speed profile, v_max = a_max = 0.2 (t_f = 3.5 s),
# Ts = 10 ms, Kp = 300 I, Kd = 50 I, omega_k = omega_k+1 = 1, T = Ts,
# D_k = 5 I (MTND, MBPD), D_k+1 = I (MBPD) (Table 3.2, Figs. 3.10-3.13).
# Not in the thesis, chosen here (docs/reproduction.md, Chapter 3):
# - the start: at rest in MTN's equilibrium, (I - J+ J) M g = 0, found from
#   the seed below, where the linearized closed loop is stable (spectral
#   radius 1); the line runs from f(seed) along (0.6, 0.8, 0);
# - the update: semi-implicit (qd += Ts qdd, then q += Ts qd), what a
#   position-controlled simulator joint fed with the new velocity does. The
#   held-acceleration update (3.13), integrator: kinematic, grows every
#   undamped null-space mode (by 1.081 per step here) and all four diverge.
#
#   redopt simulate tasks/thesis/ch3_lwr_line.yaml --compare
name: ch3_lwr_line
description: Chapter 3, LWR IV line of 0.5 m in 3.5 s (Table 3.2)
robot: lwr4
q0: {auto: rest_equilibrium, seed: [1.9502, 1.9501, -0.0222, 1.5265, 0.4021, -0.3354]}
path:
  type: line
  start: [0.200482, -0.502109, 0.284376]
  direction: [0.6, 0.8, 0]
  length: 0.5
timing: {v_max: 0.2, a_max: 0.2}
simulation:
  method: mbp
  ts: 0.01
  integrator: semi_implicit
  kp: 300
  kd: 50
  mtnd: {D: 5, target: momentum}
  mbp: {preview_steps: 1}
  mbpd: {preview_steps: 1, D: 5, D_next: 1, target: momentum}
