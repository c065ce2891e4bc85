# Situation b (thesis fig. 4.1 b): the player walks under a roof (x 0..12, underside 3 m).
# The camera behind and above stays outside the roof, which comes between it and the player.
level: ../../assets/levels/b_under_object.obj
frame_rate: 60
duration: 8.0
resolution: [1280, 720]
player: {position: [-8, 0, 0], yaw: 0}
camera: {mode: third_person, tpc_angle: 30, tpc_distance: 8, avoidance: none}
timeline:
  - {at: 0.5, screenshot: b_before}
  - {at: 1.0, left_stick: [0, 1]}     # 5 m/s to the middle of the roof, x = 6
  - {at: 3.8, left_stick: [0, 0]}
  - {at: 5.0, screenshot: b_under}
  - {at: 7.5, screenshot: b_settled}
