# A link mass of 1e-308 kg (was reported as `singular`).
files:
  r.yaml: {robot: planar3r, set: {links: [{rod: {length: 0.5, mass: 1.0e-308}}, {rod: {length: 0.5, mass: 1.0}}, {rod: {length: 0.5, mass: 1.0}}]}}
  t.yaml: {task: ch2_3r_line, set: {robot: "{tmp}/r.yaml"}}
args: [plan, t.yaml, --out, o]
exit: 2
message: "field 'links.0.rod.mass' = 1e-308: expected at least 1e-06"
