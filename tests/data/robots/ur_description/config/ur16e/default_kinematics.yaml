kinematics:
  shoulder:
    x: 0
    y: 0
    z: 0.1807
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
    x: -0.4784
    y: 0
    z: 0
    roll: 0
    pitch: 0
    yaw: 0
  wrist_1:
    x: -0.36
    y: 0
    z: 0.17415
    roll: 0
    pitch: 0
    yaw: 0
  wrist_2:
    x: 0
    y: -0.11985
    z: -2.458164590756244e-11
    roll: 1.570796327
    pitch: 0
    yaw: 0
  wrist_3:
    x: 0
    y: 0.11655
    z: -2.390480459346185e-11
    roll: 1.570796326589793
    pitch: 3.141592653589793
    yaw: 3.141592653589793
  hash: calib_1935737212149401527
