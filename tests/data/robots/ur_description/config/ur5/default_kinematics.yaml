kinematics:
  shoulder:
    x: 0
    y: 0
    z: 0.089159
    roll: 0
    pitch: 0
    yaw: 0
  upper_arm:
    x: 0
    y: 0
    z: 0
    roll: 1.570796327
    pitch: 0
    yaw: 0
  forearm:
    x: -0.425
    y: 0
    z: 0
    roll: 0
    pitch: 0
    yaw: 0
  wrist_1:
    x: -0.39225
    y: 0
    z: 0.10915
    roll: 0
    pitch: 0
    yaw: 0
  wrist_2:
    x: 0
    y: -0.09465
    z: -1.941303950897609e-11
    roll: 1.570796327
    pitch: 0
    yaw: 0
  wrist_3:
    x: 0
    y: 0.0823
    z: -1.688001216681175e-11
    roll: 1.570796326589793
    pitch: 3.141592653589793
    yaw: 3.141592653589793
  hash: calib_209549117540498681
