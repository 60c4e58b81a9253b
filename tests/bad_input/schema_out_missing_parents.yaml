# `schema --out` whose folders do not exist, two levels up: nothing is created.
args: [schema, task, --out, "{tmp}/a/b/schema.json"]
exit: 2
message: "redopt creates at most one missing folder"
