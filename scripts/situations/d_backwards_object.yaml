# Situation d (thesis fig. 4.1 d): the player backs up towards a 3 m crate (x -4..0). The
# camera behind passes over it (5.2 m up) and the crate blocks the sight line once the player
# is within ~3 m of it.
level: ../../assets/levels/d_backwards_object.obj
frame_rate: 60
duration: 8.0
resolution: [1280, 720]
player: {position: [10, 0, 0], yaw: 0}
camera: {mode: third_person, tpc_angle: 30, tpc_distance: 8, avoidance: none}
timeline:
  - {at: 0.5, screenshot: d_before}
  - {at: 1.0, left_stick: [0, -1]}    # backwards at 5 m/s; the crate stops the player at ~2.9 s
  - {at: 3.5, left_stick: [0, 0]}
  - {at: 4.5, screenshot: d_against_crate}
  - {at: 7.5, screenshot: d_settled}
