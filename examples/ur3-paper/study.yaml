# The study of Kot et al. (2021), reproduced: a UR3 on a stand whose top is its base plane, the five
# example paths at 0.1 and 0.2 m/s, and every base location on a 3 cm grid around them.
name: UR3 paper study
robot:
  urdf: ur3                 # the built-in UR3 (CB3): Table 1 of the paper as tau_max and omega_max
gravity: [0, 0, -9.81]
cell:
  objects:
    - name: stand
      plane: true           # the plane z = 0 of the base: the stand's top, solid below
      role: mount
      follows_base: true
trajectories:
  - {name: A1, path: ../paths/A.yaml, speed: 0.1}
  - {name: A2, path: ../paths/A.yaml, speed: 0.2}
  - {name: B1, path: ../paths/B.yaml, speed: 0.1}
  - {name: B2, path: ../paths/B.yaml, speed: 0.2}
  - {name: C1, path: ../paths/C.yaml, speed: 0.1}
  - {name: C2, path: ../paths/C.yaml, speed: 0.2}
  - {name: D1, path: ../paths/D.yaml, speed: 0.1}
  - {name: D2, path: ../paths/D.yaml, speed: 0.2}
  - {name: E1, path: ../paths/E.yaml, speed: 0.1}
  - {name: E2, path: ../paths/E.yaml, speed: 0.2}
search:
  spacing: 0.03             # m, the paper's grid
simulation:
  dt: 0.008                 # s, the UR controller's rate
