# The sample work cell (docs/cell-format.md): a table the robot stands on, a fixture holding a
# workpiece plate, and a fence behind and beside the table. CAD in millimetres, z up.
margin: 0.01            # m, every link and the tool keep this far from obstacles
self_margin: 0.0        # m, between the robot's own links
horizon: 0.2            # m, clearances beyond this read as "more than 0.2 m"
objects:
  - name: table
    mesh: table.stl
    units: mm
    role: mount         # the robot stands on it: an obstacle to every link but the base link
  - name: fixture
    mesh: fixture.stl
    units: mm
  - name: workpiece
    mesh: workpiece.stl
    units: mm
    role: workpiece     # the tool and the last link may touch it
  - name: fence
    mesh: fence.stl
    units: mm
