# The cell: a table the robot stands on, a fixture and the workpiece plate it holds, and a fence. Boxes
# here; for CAD use `mesh: part.stl` with `units: mm` (docs/cell-format.md).
margin: 0.01                  # m, every link and the tool keep this far from obstacles
objects:
  - name: table
    box: [1.2, 0.8, 0.04]
    xyz: [0, 0, 0.78]
    role: mount               # the robot stands on it: an obstacle to every link but the base
  - name: fixture
    box: [0.3, 0.2, 0.06]
    xyz: [0.3, 0, 0.83]
  - name: plate
    box: [0.28, 0.22, 0.008]
    xyz: [0.3, 0, 0.904]
    role: workpiece           # the tool may touch it
  - name: fence
    box: [2.0, 0.02, 1.8]
    xyz: [0, 0.71, 0.9]
