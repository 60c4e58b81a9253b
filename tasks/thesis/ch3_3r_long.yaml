# yaml-language-server: $schema=../../schemas/simulation.schema.json
# Chapter 3, §3.5, 3R planar arm on the long path (Fig. 3.1 right, Fig. 3.3):
# 1 m, 10 kg rods without gravity (Hollerbach and Suh 1987), rest to rest along
# a straight line of 1.1738 m in the direction (1, 1)/sqrt(2), bang-bang with
# a_max = sqrt(2) m/s^2 (t_f = 2 sqrt(L / a_max) = 1.822 s), Ts = 1 ms,
# Kp = 10 I, Kd = I, omega_k = omega_k+1 = 1, T = 100 Ts, D_k = 10 I.
# The start configuration and direction come from a public re-implementation
# of the thesis's 3R study; the thesis does not print them.
#
#   redopt simulate tasks/thesis/ch3_3r_long.yaml --compare
name: ch3_3r_long
description: Chapter 3, 3R planar arm, long straight path (Fig. 3.3)
robot: planar3r_heavy
q0: ["-pi/4", "3*pi/4", "-3*pi/4"]     # f(q0) = (1.4142, -0.4142) m
start: q0                              # as written (the thesis's start)
path:
  type: line
  start: ["sqrt(2)", "1 - sqrt(2)"]
  direction: [1, 1]
  length: 1.1738
timing: {a_max: "sqrt(2)"}             # bang-bang, no cruise
simulation:
  method: mbp
  ts: 0.001
  integrator: kinematic                # qdd_k constant over each step, eq. (3.13)
  kp: 10
  kd: 1
  mtnd: {D: 10, target: momentum}
  mbp: {preview_steps: 100}
  mbpd: {preview_steps: 100, D: 10, D_next: 10, target: momentum}
