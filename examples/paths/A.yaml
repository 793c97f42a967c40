# Path A: a long rectangle of lines, 0.30 m x 0.10 m, tool pointing down. Sharp corners: the TCP stops
# at each and starts again. Trajectories A1 and A2 are this path at 0.1 and 0.2 m/s.
name: A
closed: true
start: [-0.15, -0.05, 0.0]
orientation: {rpy_deg: [180, 0, 0]}
timing: {speed: 0.1, accel: 1.0}
segments:
  - line: [0.15, -0.05, 0.0]
  - line: [0.15, 0.05, 0.0]
  - line: [-0.15, 0.05, 0.0]
  - line: [-0.15, -0.05, 0.0]
