# yaml-language-server: $schema=../../../schemas/simulation.schema.json
# Fig. 3.4: MBP on the 3R long path with the preview window T = 100 Ts.
#   redopt simulate tasks/thesis/ch3_3r_preview/T100.yaml
extends: ../ch3_3r_long.yaml
name: ch3_3r_preview_T100
description: Fig. 3.4, 3R long path, MBP with T = 100 Ts
simulation:
  method: mbp
  mbp: {preview_steps: 100}
