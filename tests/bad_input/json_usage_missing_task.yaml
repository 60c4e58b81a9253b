# A usage error under --json: a JSON error document on stdout.
args: [plan, --json]
exit: 2
message: '"error": "Missing argument ''TASK''. (usage: redopt plan [OPTIONS] TASK)", "exit_code": 2'
