# yaml-language-server: $schema=../schemas/robot.schema.json
# 3R planar arm of the thesis's §2.4 (Tables 2.1-2.3): three links of 0.5 m,
# 1 kg uniform rods (I = m l^2 / 12), moving in the horizontal xy plane: the
# joint axes are vertical, so gravity (along -z) produces no joint torque.
name: planar3r
description: 3R planar arm, 0.5 m / 1 kg uniform links, horizontal plane (thesis §2.4)
kinematics:
  dh:   # standard DH: T_i = Rz(theta_i + offset) Tz(d) Tx(a) Rx(alpha)
    - {a: 0.5, alpha: 0, d: 0}
    - {a: 0.5, alpha: 0, d: 0}
    - {a: 0.5, alpha: 0, d: 0}
links:
  - rod: {length: 0.5, mass: 1.0}
  - rod: {length: 0.5, mass: 1.0}
  - rod: {length: 0.5, mass: 1.0}
joints:   # position [rad], velocity [rad/s], torque [Nm]
  - {position: [-pi, pi], velocity: 10, torque: 20}
  - {position: [-pi, pi], velocity: 10, torque: 20}
  - {position: [-pi, pi], velocity: 10, torque: 20}
gravity: [0, 0, -9.81]
task: position_xy
