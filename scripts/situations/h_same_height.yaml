# Same-height object (thesis 4.1, fig. 4.5 e): the player walks under a gate whose lintel's
# underside (5.25 m) is 5 cm above the camera's height (5.2 m). The sight line to the player
# passes below the lintel, but the camera's sphere scrapes it while the camera passes under
# (the player at x ~6.9, where the script stops for two seconds); with sphere avoidance the
# penalty pushes the camera back and down.
level: ../../assets/levels/h_same_height.obj
frame_rate: 60
duration: 10.0
resolution: [1280, 720]
player: {position: [-4, 0, 0], yaw: 0}
camera: {mode: third_person, tpc_angle: 30, tpc_distance: 8, avoidance: none}
timeline:
  - {at: 0.5, screenshot: h_before}
  # 0.62 on the stick is half speed, 2.5 m/s, after the XNA dead zone (0.24, rescaled).
  - {at: 1.0, left_stick: [0, 0.62]}
  - {at: 5.4, left_stick: [0, 0]}     # player at x ~6.9: the camera stops right under the lintel
  - {at: 6.5, screenshot: h_camera_under_lintel}
  - {at: 7.5, left_stick: [0, 0.62]}  # walk on: the camera comes out from under it
  - {at: 9.0, left_stick: [0, 0]}
  - {at: 9.8, screenshot: h_settled}
