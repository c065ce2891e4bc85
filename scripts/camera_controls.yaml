# Camera controls through the pad: the zoom and TPC-angle extremes and the middle of each
# mode switch's blend, on the tour level in the open west yard, facing the 4 m high wall
# 15 m ahead (see assets/README.md), where no sight line is blocked. Every value
# below is reached the way a player reaches it, by holding the D-pad or the right stick
# until the camera's clamp stops it (camera/include/gamecam/camera_settings.h: zoom 25 m/s,
# TPC distance 1..100 m, isometric 5..250 m; TPC angle 78 deg/s, -85..85 deg).
level: ../assets/levels/tour.obj
frame_rate: 60
duration: 36.0
resolution: [1280, 720]
player: {position: [-22, 0, -10], yaw: 0}
camera:
  mode: third_person
  tpc_angle: 30
  tpc_distance: 8
  ic_distance: 60
  ic_look_dir: [-1, -1, -1]
  avoidance: ray
timeline:
  - {at: 0.5, screenshot: cc_start}              # third person, 8 m at 30 deg
  # Zoom: D-pad up to the 1 m clamp (reached after 0.28 s), down to 100 m (3.96 s), back.
  - {at: 1.0, hold: dpad_up, for: 1.0}
  - {at: 2.8, screenshot: cc_zoom_min}
  - {at: 3.0, hold: dpad_down, for: 4.5}
  - {at: 9.0, screenshot: cc_zoom_max}
  - {at: 9.5, hold: dpad_up, for: 3.68}          # 100 - 25 * 3.68 = 8 m again
  # TPC angle: stick down raises the camera to the 85 deg clamp (0.7 s), up lowers it to
  # -85 deg (2.2 s), where the ray keeps the camera above the floor, looking up.
  - {at: 13.5, right_stick: [0, -1], for: 1.0}
  - {at: 15.5, screenshot: cc_angle_max}
  - {at: 16.0, right_stick: [0, 1], for: 2.5}
  - {at: 19.5, screenshot: cc_angle_min}
  - {at: 20.0, right_stick: [0, -1], for: 1.474}  # -85 + 78 * 1.474 = 30 deg again
  # Mode switches on Y (third person -> isometric -> first person -> third person), each
  # shot 0.2 s after the press, about a third of the way through the spring's blend.
  - {at: 22.5, press: y}
  - {at: 22.7, screenshot: cc_blend_to_isometric}
  - {at: 24.5, screenshot: cc_isometric}
  # Isometric zoom: D-pad up to the 5 m clamp (2.2 s), then back out to 60 m.
  - {at: 25.0, hold: dpad_up, for: 2.5}
  - {at: 28.0, screenshot: cc_isometric_zoom_min}
  - {at: 28.5, hold: dpad_down, for: 2.2}
  - {at: 31.0, press: y}
  - {at: 31.2, screenshot: cc_blend_to_first_person}
  - {at: 33.0, screenshot: cc_first_person}
  - {at: 33.5, press: y}
  - {at: 33.7, screenshot: cc_blend_to_third_person}
  - {at: 35.5, screenshot: cc_third_person_again}
