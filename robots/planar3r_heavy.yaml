# yaml-language-server: $schema=../schemas/robot.schema.json
# 3R planar arm of the thesis's §3.5 (torque-control study): three links of
# 1 m, 10 kg uniform rods, in the horizontal xy plane (no gravity torque).
name: planar3r_heavy
description: 3R planar arm, 1 m / 10 kg uniform links, horizontal plane (thesis §3.5)
kinematics:
  dh:   # standard DH: T_i = Rz(theta_i + offset) Tz(d) Tx(a) Rx(alpha)
    - {a: 1.0, alpha: 0, d: 0}
    - {a: 1.0, alpha: 0, d: 0}
    - {a: 1.0, alpha: 0, d: 0}
links:
  - rod: {length: 1.0, mass: 10.0}
  - rod: {length: 1.0, mass: 10.0}
  - rod: {length: 1.0, mass: 10.0}
joints:   # the thesis gives no limits for this arm; these are generous placeholders
  - {position: [-pi, pi], velocity: 10, torque: 1000}
  - {position: [-pi, pi], velocity: 10, torque: 1000}
  - {position: [-pi, pi], velocity: 10, torque: 1000}
gravity: [0, 0, -9.81]
task: position_xy
