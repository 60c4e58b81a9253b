# A storage that is a text file, not a database.
files:
  t.yaml: {task: ch2_3r_line, set: {planner.method: pgv}}
  notes.db: "not a database\n"
args: [tune, t.yaml, --grid, "planner.pgv.delta=0:0.01:0.005", --sampler, random, --trials, "2", --storage, "sqlite:///{tmp}/notes.db", --out, tuned]
exit: 2
message: "file is not a database"
