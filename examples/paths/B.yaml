# Path B: arcs and a full circle joined tangentially, so the TCP never stops between start and end:
# a half circle of radius 0.10 m, a short line, a full circle of radius 0.05 m, a half circle of
# radius 0.10 m about another centre and a closing line.
name: B
closed: true
start: [0.0, -0.1, 0.0]
orientation: {rpy_deg: [180, 0, 0]}
timing: {speed: 0.1, accel: 1.0}
segments:
  - arc: {via: [0.1, 0.0, 0.0], to: [0.0, 0.1, 0.0]}
  - line: [-0.05, 0.1, 0.0]
  - circle: {center: [-0.05, 0.05, 0.0], axis: [0, 0, 1]}
  - line: [-0.1, 0.1, 0.0]
  - arc: {center: [-0.1, 0.0, 0.0], axis: [0, 0, 1], angle_deg: 180}
  - line: [0.0, -0.1, 0.0]
