# A 7-joint URDF arm (example-robot-data, not shipped) driven past every limit by MTND
# with the old defaults (update 3.13, D = 10 on the whole momentum).
files:
  xarm7.yaml: |
    name: xarm7
    kinematics:
      urdf:
        example_robot_data: xarm_description/urdf/xarm7.urdf
        end_effector: link_eef
    task: position
    frozen: {7: 0.0}
  sim.yaml: |
    name: xarm_sim
    robot: xarm7.yaml
    q0: [0, -0.3, 0, 0.6, 0, 0.9]
    path: {type: line, start: [0.356032, 0.000004, 0.313235], end: [0.356032, 0.4, 0.25]}
    timing: {t_f: 1.0, a_max: 10}
    start: q0
    simulation: {method: mtnd, ts: 0.001, kp: 400, kd: 40, integrator: kinematic, mtnd: {D: 10, target: momentum}}
args: [simulate, sim.yaml, --out, o]
exit: 3
message: "limit_violation: the motion breaks the robot's limits"
summary: {o/summary.json: {status: limit_violation}}
