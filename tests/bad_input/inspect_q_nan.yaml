# `inspect --q` with a nan.
args: [inspect, planar3r, --q, "nan,1,2"]
exit: 2
message: "--q: value 1 is nan; expected a finite angle"
