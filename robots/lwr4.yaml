# yaml-language-server: $schema=../schemas/robot.schema.json
# KUKA LWR IV, DH frames of the thesis's Table B.2 (frame 7 at the flange,
# d7 = 0.078 m, alpha_7 = pi/2); the base frame sits at the shoulder (no
# base offset), as in the thesis.
#
# Dynamics: KUKA publishes none; the thesis uses Gaz et al.'s (2014) numeric
# model. These per-link values are the physically consistent set FITTED to
# that model (../shared/robots-data/lwr4_fitted.yaml): B(q) to ~1e-5
# relative, g(q) to ~1.4 % (the wrist joints 5-7 carry most of that error).
# The fit puts frame 7 at the wrist centre (d7 = 0, alpha_7 = 0); link 7's
# centre of mass and inertia are re-expressed here in the flange frame of
# Table B.2 (p' = Rx(pi/2)^T (p - 0.078 z), I' = Rx(pi/2)^T I Rx(pi/2)).
#
# Limits: Table B.1. Joint 7 does not move the flange centre and is frozen
# (n = 6, m = 3), as in the thesis.
name: lwr4
description: KUKA LWR IV, Table B.2 frames, dynamics fitted to Gaz's model, joint 7 frozen
kinematics:
  dh:   # standard DH: T_i = Rz(theta_i + offset) Tz(d) Tx(a) Rx(alpha)
    - {a: 0, alpha: "pi/2", d: 0}
    - {a: 0, alpha: "-pi/2", d: 0}
    - {a: 0, alpha: "-pi/2", d: 0.4}
    - {a: 0, alpha: "pi/2", d: 0}
    - {a: 0, alpha: "pi/2", d: 0.39}
    - {a: 0, alpha: "-pi/2", d: 0}
    - {a: 0, alpha: "pi/2", d: 0.078}
links:   # mass [kg], com [m] and inertia about the com [kg m^2] in the DH frame above
  - {mass: 2.693708785, com: [2.598551393e-19, 1.34370817e-18, 1.680166036e-05], inertia: {ixx: 0.007888872911, iyy: 0.006080394205, izz: 0.007888872919, ixy: -5.457882837e-22, ixz: 1.554734931e-07, iyz: -3.839200794e-17}}
  - {mass: 2.692600011, com: [0.0001205973076, -0.002016897363, 0.07652480178], inertia: {ixx: 0.007817900716, iyy: 0.007175420558, izz: 0.005442945328, ixy: -6.540357057e-07, ixz: 2.464979109e-05, iyz: 0.0001272624506}}
  - {mass: 2.690363568, com: [-0.0003359779921, 0.1085166277, -0.001383407458], inertia: {ixx: 0.007988189332, iyy: 0.005368375119, izz: 0.007047221311, ixy: 0.0002644041564, ixz: 9.885358817e-07, iyz: -0.0003561015358}}
  - {mass: 2.686066537, com: [-1.019591654e-06, 0.000665115383, 0.04773903977], inertia: {ixx: 0.007538816327, iyy: 0.006545298145, izz: 0.00541011856, ixy: 2.321526193e-08, ixz: -1.493657355e-07, iyz: -0.0004471301071}}
  - {mass: 1.676570945, com: [2.716601863e-08, -0.1231832872, -0.009383707419], inertia: {ixx: 0.005117555039, iyy: 0.003120838306, izz: 0.004374600018, ixy: 1.545915901e-08, ixz: 4.470158794e-08, iyz: 0.001515290661}}
  - {mass: 1.550589814, com: [6.461790063e-08, 0.005318037048, 0.01015784003], inertia: {ixx: 0.003912587623, iyy: 0.003489137642, izz: 0.003018165531, ixy: -1.309742171e-08, ixz: -1.430647901e-07, iyz: 7.370744129e-05}}
  - {mass: 0.2983590832, com: [-3.576322872e-08, -0.076636252557, 2.483408046e-07], inertia: {ixx: 0.0001194498921, iyy: 0.0001202997117, izz: 0.0001183195915, ixy: 6.101770758e-11, ixz: -2.618171801e-08, iyz: 1.27068183e-10}}
joints:   # Table B.1: position [rad], velocity [rad/s], torque [Nm]
  - {position: [-2.97, 2.97], velocity: 1.92, torque: 176}
  - {position: [-2.09, 2.09], velocity: 1.92, torque: 176}
  - {position: [-2.97, 2.97], velocity: 2.23, torque: 100}
  - {position: [-2.09, 2.09], velocity: 2.23, torque: 100}
  - {position: [-2.97, 2.97], velocity: 3.56, torque: 100}
  - {position: [-2.09, 2.09], velocity: 3.21, torque: 38}
  - {position: [-2.97, 2.97], velocity: 3.21, torque: 38}
gravity: [0, 0, -9.80665]
task: position
frozen: {7: 0.0}
