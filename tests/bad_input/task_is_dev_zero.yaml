# `redopt plan /dev/zero`.
args: [plan, /dev/zero]
exit: 2
message: "not a regular file"
