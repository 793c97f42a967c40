# Path E: a 3-D loop that climbs 0.10 m and comes down again, corners blended with 60 mm arcs, the tool
# x axis following the path direction (tool z kept as close to straight down as the tangent allows).
# On each blend the tool's turn rate ramps up and down over 30 mm (tangent_ramp), so its angular
# velocity stays continuous; the reorientation limits slow the TCP on the blends.
name: E
closed: true
start: [-0.1, -0.1, 0.0]
orientation: {follow_tangent: true, down: [0, 0, -1], tangent_ramp: 0.03}
timing: {speed: 0.1, accel: 1.0, angular_speed_deg: 180, angular_accel_deg: 3600}
segments:
  - line: {to: [0.1, -0.1, 0.1], blend_radius: 0.06}
  - line: {to: [0.1, 0.1, 0.1], blend_radius: 0.06}
  - line: {to: [-0.1, 0.1, 0.0], blend_radius: 0.06}
  - line: [-0.1, -0.1, 0.0]
