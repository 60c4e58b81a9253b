# A full-pose path (m = 6) on a robot with 5 active joints: refused at validation.
files:
  t.yaml: {task: xarm7_pose_line, set: {robot: z1, q0: [0, 1.5, -1.0, -0.5, 0]}}
args: [validate, t.yaml]
exit: 2
message: "the task has m = 6 coordinates but robot 'z1' has 5 active joints"
