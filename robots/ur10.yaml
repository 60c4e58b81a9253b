# yaml-language-server: $schema=../schemas/robot.schema.json
# UR10 (CB3), in the DH convention of the thesis's Table A.2 (alpha_1 = -pi/2,
# a_2, a_3 > 0, alpha_4 = -pi/2, alpha_5 = pi/2), so that the thesis's joint
# configurations (Table 2.4) apply as printed.
#
# Lengths: the manufacturer's (d1 = 0.1273, a2 = 0.612, a3 = 0.5723,
# d4 = 0.163941, d5 = 0.1157, d6 = 0.0922 m), not Table A.2's (0.128, 0.6127,
# 0.5716, 0.1639, 0.1157, and d6 = 0.922, a misprint of 0.0922). They differ
# by up to 0.7 mm. These are the lengths the dynamics below come with, and the
# ones of the example-robot-data URDF. In this convention the joint angles
# are the URDF's (identity map), and positions agree with the URDF's
# base_link frame (tests/test_robots.py checks FK to 1e-6 m).
#
# Dynamics: the thesis uses the identified model of Gaz et al. (2018), which
# is not public. These are the MANUFACTURER's values
# (../shared/robots-data/ur10.md, from Universal_Robots_ROS2_Description),
# given there in the UR DH frames. Each UR DH frame i is the thesis's frame i
# turned by pi about its z axis, so a centre of mass (x, y, z) becomes
# (-x, -y, z), and the inertia tensor keeps ixx, iyy, izz and ixy while ixz
# and iyz change sign.
#
# Limits: Table A.1. Joint 6 does not move the flange centre and is frozen
# (n = 5, m = 3), as in the thesis.
name: ur10
description: UR10 (CB3), thesis DH convention, manufacturer dynamics, joint 6 frozen
kinematics:
  dh:   # standard DH: T_i = Rz(theta_i + offset) Tz(d) Tx(a) Rx(alpha)
    - {a: 0, alpha: "-pi/2", d: 0.1273}
    - {a: 0.612, alpha: 0, d: 0}
    - {a: 0.5723, alpha: 0, d: 0}
    - {a: 0, alpha: "-pi/2", d: 0.163941}
    - {a: 0, alpha: "pi/2", d: 0.1157}
    - {a: 0, alpha: 0, d: 0.0922}
links:   # mass [kg], com [m] and inertia about the com [kg m^2] in the DH frame above
  - {mass: 7.1, com: [-0.021, 0, 0.027], inertia: {ixx: 0.03408, iyy: 0.03529, izz: 0.02156, ixy: 2e-05, ixz: 0.00425, iyz: -8e-05}}
  - {mass: 12.7, com: [-0.38, 0, 0.158], inertia: {ixx: 0.02814, iyy: 0.77068, izz: 0.76943, ixy: 5e-05, ixz: 0.01561, iyz: -2e-05}}
  - {mass: 4.27, com: [-0.24, 0, 0.068], inertia: {ixx: 0.01014, iyy: 0.30928, izz: 0.30646, ixy: 8e-05, ixz: -0.00916, iyz: 0}}
  - {mass: 2.0, com: [0, -0.007, 0.018], inertia: {ixx: 0.00296, iyy: 0.00222, izz: 0.00258, ixy: -1e-05, ixz: 0, iyz: 0.00024}}
  - {mass: 2.0, com: [0, -0.007, 0.018], inertia: {ixx: 0.00296, iyy: 0.00222, izz: 0.00258, ixy: -1e-05, ixz: 0, iyz: 0.00024}}
  - {mass: 0.365, com: [0, 0, -0.026], inertia: {ixx: 0.0004, iyy: 0.00041, izz: 0.00034, ixy: 0, ixz: 0, iyz: 0}}
# Acceleration bounds [rad/s^2] are not in Table A.1 (nor in UR's published
# data): the values below are illustrative, for `limits.acceleration: true`
# (tasks/beyond/), and apply to no thesis task.
joints:   # Table A.1: position [rad], velocity [rad/s], torque [Nm]; names as in the URDF
  - {name: shoulder_pan_joint, position: ["-2*pi", "2*pi"], velocity: 2.10, torque: 330, acceleration: 15}
  - {name: shoulder_lift_joint, position: ["-2*pi", "2*pi"], velocity: 2.10, torque: 330, acceleration: 15}
  - {name: elbow_joint, position: ["-2*pi", "2*pi"], velocity: 3.14, torque: 150, acceleration: 15}
  - {name: wrist_1_joint, position: ["-2*pi", "2*pi"], velocity: 3.14, torque: 56, acceleration: 25}
  - {name: wrist_2_joint, position: ["-2*pi", "2*pi"], velocity: 3.14, torque: 56, acceleration: 25}
  - {name: wrist_3_joint, position: ["-2*pi", "2*pi"], velocity: 3.14, torque: 56, acceleration: 25}
gravity: [0, 0, -9.81]
task: position
frozen: {6: 0.0}
