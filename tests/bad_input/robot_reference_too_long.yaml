# A robot reference with a 305-byte file name (found by tests/test_fuzz.py: it was exit 70).
files:
  t.yaml: "name: t\nrobot: xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx.yaml\nq0: [0, 1, 2]\npath: {type: line, start: [1, 0], end: [1, 1]}\n"
args: [validate, t.yaml]
exit: 2
message: "a part of the path is 305 bytes long; file systems name at most 255"
