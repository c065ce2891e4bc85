# Situation e (thesis fig. 4.1 e): the player backs up towards a 12 m high, 12 m thick block
# (face at x = 0). Too big to get between camera and player, it swallows the camera: from
# x < 6.9 on the camera is inside it.
level: ../../assets/levels/e_backwards_wall.obj
frame_rate: 60
duration: 8.0
resolution: [1280, 720]
player: {position: [10, 0, 0], yaw: 0}
camera: {mode: third_person, tpc_angle: 30, tpc_distance: 8, avoidance: none}
timeline:
  - {at: 0.5, screenshot: e_before}
  - {at: 1.0, left_stick: [0, -1]}    # backwards at 5 m/s; the wall stops the player at ~2.9 s
  - {at: 3.5, left_stick: [0, 0]}
  - {at: 4.5, screenshot: e_against_wall}
  - {at: 7.5, screenshot: e_settled}
