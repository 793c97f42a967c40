# A seam on the plate: lines joined by 15 mm blends, so the tool never stops at the corners; the tool
# points down and tilts 15 degrees on the last leg. Every key: docs/path-format.md.
name: seam
closed: false
start: [0.20, -0.07, 0.92]
orientation: {rpy_deg: [180, 0, 0]}
timing: {speed: 0.05, accel: 0.5}
segments:
  - line: {to: [0.40, -0.07, 0.92], blend_radius: 0.015}
  - line: {to: [0.40, 0.07, 0.92], blend_radius: 0.015}
  - line: {to: [0.20, 0.07, 0.92], rpy_deg: [180, 15, 0]}
