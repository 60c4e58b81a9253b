# yaml-language-server: $schema=../../../schemas/simulation.schema.json
# Fig. 3.4: MBP on the 3R long path with the preview window T = 900 Ts.
#   redopt simulate tasks/thesis/ch3_3r_preview/T900.yaml
extends: ../ch3_3r_long.yaml
name: ch3_3r_preview_T900
description: Fig. 3.4, 3R long path, MBP with T = 900 Ts
simulation:
  method: mbp
  mbp: {preview_steps: 900}
