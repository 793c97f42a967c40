# A starter study written by `wearplace init`: a UR3 on a table beside a fixture, gluing a blended
# seam. It runs as is (`wearplace run study.yaml`, a few seconds); then make it yours:
#   1. robot.urdf: your URDF file instead of the built-in ur3 (package:// meshes: robot.package_paths);
#   2. cell.yaml: your CAD (STL, OBJ, PLY, glTF, DAE, 3MF, STEP, IGES) with its units;
#   3. path.yaml: your tool path (lines, arcs, blends; or a URScript program, path: glue.script; or a
#      timed CSV, path: cam.csv, or an RTDE log's TCP poses, path: {rtde_log: run.csv, placement:
#      {xyz: [x, y, z]}}, kept at their own times);
#   4. search.region: where the base may stand.
# `wearplace validate study.yaml` prints what was understood and how long the search will take.
# Every key: docs/study-format.md.
name: My cell
robot:
  urdf: ur3                   # a URDF file, or a built-in robot: ur3
  tool:
    tcp_xyz: [0, 0, 0.12]     # TCP in the tool0 frame (m)
    mass: 0.5                 # kg
    com: [0, 0, 0.06]         # m, in tool0
    capsules:                 # collision shapes of the tool, in tool0 (m)
      - {from: [0, 0, 0], to: [0, 0, 0.10], radius: 0.025}
    # roll: {free: true, samples: 12}   # a round tool (nozzle, torch): its turn about the TCP's z is free
cell: cell.yaml               # or the objects inline
trajectories:
  - name: seam
    path: path.yaml
    speed: 0.05               # m/s
    weight: 4                 # used 4 times as often as the next one
  - name: seam-fast
    path: path.yaml
    speed: 0.1
    weight: 1
search:
  region: {min: [-0.55, -0.35, 0.8], max: [0.1, 0.35, 0.8]}   # base origins (cell frame, m)
  height: 0.8                 # a 2-D search on the table top
  spacing: 0.05               # m (the paper: 0.03)
  reference: {xyz: [-0.1, 0.0, 0.8]}   # your own proposal: the report says how much better B is
  # refine: false             # the best locations are refined past the grid (default on)
simulation:
  dt: 0.008                   # s
