# Situation a (thesis fig. 4.1 a): the player walks off a 6 m brink. The third-person camera
# keeps its angle, so after the drop the brink blocks the sight line and the camera (5.2 m
# up, 6.9 m behind) sits inside the upper platform. Level: assets/levels/a_ledge.obj.
level: ../../assets/levels/a_ledge.obj
frame_rate: 60
duration: 10.0
resolution: [1280, 720]
player: {position: [-12, 6, 0], yaw: 0}
camera: {mode: third_person, tpc_angle: 30, tpc_distance: 8, avoidance: none}
timeline:
  - {at: 0.5, screenshot: a_before}
  - {at: 1.0, left_stick: [0, 1]}     # 5 m/s towards the brink at x = 0 (reached at ~3.4 s)
  - {at: 4.7, left_stick: [0, 0]}     # fell 6 m (~1.1 s) and landed ~5.5 m past the brink
  - {at: 5.5, screenshot: a_after_drop}
  - {at: 9.5, screenshot: a_settled}
