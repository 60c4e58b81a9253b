# A shipped simulation on a robot file with tight limits: range, velocity and torque broken.
files:
  tight.yaml: {robot: planar3r_heavy, set: {joints: [{position: [-0.5, 0.5], velocity: 0.1, torque: 1}, {position: [-0.5, 0.5], velocity: 0.1, torque: 1}, {position: [-0.5, 0.5], velocity: 0.1, torque: 1}]}}
  sim.yaml: {task: ch3_3r_short, set: {robot: "{tmp}/tight.yaml"}}
args: [simulate, sim.yaml, --out, o]
exit: 3
message: "times its velocity limit"
summary: {o/summary.json: {status: limit_violation}}
