kinematics:
  shoulder:
    x: 0
    y: 0
    z: 0.1519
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
    x: -0.24365
    y: 0
    z: 0
    roll: 0
    pitch: 0
    yaw: 0
  wrist_1:
    x: -0.21325
    y: 0
    z: 0.11235
    roll: 0
    pitch: 0
    yaw: 0
  wrist_2:
    x: 0
    y: -0.08535
    z: -1.750557762378351e-11
    roll: 1.570796327
    pitch: 0
    yaw: 0
  wrist_3:
    x: 0
    y: 0.0819
    z: -1.679797079540562e-11
    roll: 1.570796326589793
    pitch: 3.141592653589793
    yaw: 3.141592653589793
  hash: calib_9122066269688285636
