# A simulation's t_f of 2^63 s (found by tests/test_fuzz.py: numpy warned of a division by zero).
files:
  t.yaml: {task: ch3_3r_short, set: {timing: {a_max: 1, t_f: 9223372036854775808}}}
args: [validate, t.yaml]
exit: 2
message: "field 'timing.t_f' = 9223372036854775808: expected at most 100000"
not_in_output: [Warning]
