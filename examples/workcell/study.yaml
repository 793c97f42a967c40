# The sample work cell: a UR3 on a table beside a fixture that holds a plate; the tool glues the plate's
# edge at two speeds. Where on the table should the robot stand? A 2-D search over the table top.
#   wearplace run examples/workcell/study.yaml
name: Work cell gluing
robot:
  urdf: ur3
  tool:
    tcp_xyz: [0, 0, 0.10]
    mass: 0.4
    com: [0, 0, 0.05]
    capsules:
      - {from: [0, 0, 0.0], to: [0, 0, 0.08], radius: 0.02}
cell: ../../assets/cells/workcell/cell.yaml
trajectories:
  - {name: glue-slow, path: edge.yaml, speed: 0.05, weight: 3}
  - {name: glue-fast, path: edge.yaml, speed: 0.1, weight: 1}
search:
  region: {min: [-0.57, -0.37, 0.8], max: [0.12, 0.37, 0.8]}
  height: 0.8
  spacing: 0.03
  reference: {xyz: [-0.09, 0.0, 0.8]}   # the designer's first idea: straight behind the fixture
