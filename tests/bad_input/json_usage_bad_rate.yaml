# A value of the wrong type under --json.
args: [export, r, --rate, abc, --json]
exit: 2
message: '"exit_code": 2'
