# Gluing the edge of the sample cell's workpiece plate (assets/cells/workcell): a rectangle 10 mm inside
# the plate's edge, 12 mm above its top (z = 0.908 m), tool pointing down; the corners blended with 20 mm arcs so that the tool never stops on the way.
name: plate edge
closed: true
start: [0.19, -0.08, 0.92]
orientation: {rpy_deg: [180, 0, 0]}
timing: {speed: 0.05, accel: 0.5}
segments:
  - line: {to: [0.41, -0.08, 0.92], blend_radius: 0.02}
  - line: {to: [0.41, 0.08, 0.92], blend_radius: 0.02}
  - line: {to: [0.19, 0.08, 0.92], blend_radius: 0.02}
  - line: [0.19, -0.08, 0.92]
