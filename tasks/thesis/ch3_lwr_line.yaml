# Chapter 3, §3.5, KUKA LWR IV (joint 7 frozen, n = 6, m = 3) along a 0.5 m
# line with a trapezoidal speed profile, v_max = a_max = 0.2 (t_f = 3.5 s),
# Ts = 10 ms, Kp = 300 I, Kd = 50 I, omega_k = omega_k+1 = 1, T = Ts,
# D_k = 5 I (MTND, MBPD), D_k+1 = I (MBPD) (Table 3.2, Figs. 3.10-3.13).
# Not in the thesis, chosen here: the line of the Chapter 2 LWR task, from
# (-0.4, 0.25, 0.3) m along (0.8, 0, 0.6), and q0 on its start, reached by
# minimum-norm Gauss-Newton from that task's configuration.
#
#   redopt simulate tasks/thesis/ch3_lwr_line.yaml --compare
name: ch3_lwr_line
description: Chapter 3, LWR IV line of 0.5 m in 3.5 s (Table 3.2)
robot: lwr4
q0: [-1.121263, 1.800978, -0.549387, 1.707377, 2.42994, 0.289575]
path:
  type: line
  start: [-0.4, 0.25, 0.3]
  direction: [0.8, 0, 0.6]
  length: 0.5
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
output: results/ch3_lwr_line
