# A small study (196 candidates, one trajectory) for quick whole-pipeline runs: the sanitizer stage of CI
# runs it through the instrumented binary.
name: small study
robot: {urdf: ur3}
cell:
  objects:
    - {name: stand, plane: true, role: mount, follows_base: true}
trajectories:
  - {name: A1, path: ../../examples/paths/A.yaml, speed: 0.1}
search:
  spacing: 0.1
  region: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.0]}
  reference: {xyz: [0.0, 0.3, -0.25]}
