# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Chapter 3, §3.5, KUKA LWR IV (joint 7 frozen, n = 6, m = 3) along a circle
# of radius R = 0.2 m (1.257 m) with a trapezoidal speed profile,
# v_max = a_max = 0.2 (t_f = 7.28 s), Ts = 10 ms, Kp = 300 I, Kd = 50 I,
# T = Ts, D_k = 5 I, D_k+1 = I (Table 3.3, Figs. 3.14-3.16).
# Not in the thesis, chosen here (docs/reproduction.md, Chapter 3): the
# circle lies in the xz plane through x0 = f(seed), centred at x0 - 0.2 x;
# the start is at rest in MTN's equilibrium nearest the seed; the update is
# semi-implicit (see ch3_lwr_line.yaml).
#
#   redopt simulate tasks/thesis/ch3_lwr_circle.yaml --compare
name: ch3_lwr_circle
description: Chapter 3, LWR IV circle R = 0.2 m in 7.28 s (Table 3.3)
robot: lwr4
q0: {auto: rest_equilibrium, seed: [2.012, 1.4965, -0.023, 1.3003, 0.3483, -0.3877]}
path:
  type: circle
  centre: [-0.002477, -0.417433, 0.488549]
  radius: 0.2
  axes: [[1, 0, 0], [0, 0, 1]]
  start_angle: 0
  sweep: "2*pi"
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
