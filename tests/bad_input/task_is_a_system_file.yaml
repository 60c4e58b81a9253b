# A system file given as a task: its contents are not quoted.
args: [plan, /etc/passwd]
exit: 2
message: "expected a YAML mapping of fields at the top level"
not_in_output: ["root:"]
