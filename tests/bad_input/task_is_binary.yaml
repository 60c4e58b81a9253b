# A binary file as the task.
files:
  binary.yaml: {hex: "7f454c460201010000000000d0a0ff00"}
args: [plan, binary.yaml]
exit: 2
message: "not a UTF-8 text file"
