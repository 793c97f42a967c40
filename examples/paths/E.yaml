# Path E: a 3-D loop that climbs 0.10 m and comes down again, corners blended with 50 mm arcs, the tool
# x axis following the path direction (tool z kept as close to straight down as the tangent allows).
name: E
closed: true
start: [-0.1, -0.1, 0.0]
orientation: {follow_tangent: true, down: [0, 0, -1]}
timing: {speed: 0.1, accel: 1.0, angular_speed_deg: 120, angular_accel_deg: 720}
segments:
  - line: {to: [0.1, -0.1, 0.1], blend_radius: 0.05}
  - line: {to: [0.1, 0.1, 0.1], blend_radius: 0.05}
  - line: {to: [-0.1, 0.1, 0.0], blend_radius: 0.05}
  - line: [-0.1, -0.1, 0.0]
