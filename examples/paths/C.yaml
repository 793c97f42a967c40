# Path C: short zig-zag segments (about 85 mm) with frequent direction changes and a stop at each
# corner, then a straight return: the hardest case for speed and acceleration.
name: C
closed: true
start: [-0.15, 0.0, 0.0]
orientation: {rpy_deg: [180, 0, 0]}
timing: {speed: 0.1, accel: 1.0}
segments:
  - line: [-0.12, 0.04, 0.0]
  - line: [-0.09, -0.04, 0.0]
  - line: [-0.06, 0.04, 0.0]
  - line: [-0.03, -0.04, 0.0]
  - line: [0.0, 0.04, 0.0]
  - line: [0.03, -0.04, 0.0]
  - line: [0.06, 0.04, 0.0]
  - line: [0.09, -0.04, 0.0]
  - line: [0.12, 0.04, 0.0]
  - line: [0.15, 0.0, 0.0]
  - line: [0.15, -0.08, 0.0]
  - line: [-0.15, -0.08, 0.0]
  - line: [-0.15, 0.0, 0.0]
