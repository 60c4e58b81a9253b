# A 1001 x 1001 x 1001 tune grid.
files:
  t.yaml: {task: ch2_3r_line}
args: [tune, t.yaml, -m, pgv, --grid, "planner.pgv.delta=0:1:0.001", --grid, "limits.torque_scale=0:1:0.001", --grid, "limits.velocity_scale=0:1:0.001", --out, o]
exit: 2
message: "the grid has 1,003,003,001 points"
absent: [o/grid.csv]
