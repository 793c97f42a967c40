# Path D: a glue seam around a part, as in real use: corners blended with arcs of 40 mm (or, in UR
# style, a blend that starts 30 mm before the waypoint), the torch tilted by 20 degrees along one side,
# and a slow section at half speed.
name: D
closed: true
start: [-0.12, -0.08, 0.0]
orientation: {rpy_deg: [180, 0, 0]}
timing: {speed: 0.1, accel: 1.0, angular_speed_deg: 90, angular_accel_deg: 360}
segments:
  - line: {to: [0.12, -0.08, 0.0], blend_radius: 0.04}
  - line: {to: [0.12, 0.02, 0.0], blend_radius: 0.04, rpy_deg: [180, 20, 0]}
  - line: {to: [0.02, 0.10, 0.0], blend_distance: 0.03, rpy_deg: [180, 20, 0]}
  - line: {to: [-0.12, 0.10, 0.0], blend_radius: 0.04, speed_fraction: 0.5, rpy_deg: [180, 0, 0]}
  - line: [-0.12, -0.08, 0.0]
