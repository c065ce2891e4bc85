# The corpus: TORCS's street-1 road track as Debian's torcs-data packages it (AC3D .acc,
# 25,785 vertices, 2.3 x 1.55 km, Y-up, metres; a city circuit between houses, textures
# in SGI .rgb and PNG next to the model, some named but not shipped, which warn).
# Outside the repository, hence the absolute path: `scripts/install-deps test` installs it.
# The player stands on the road (a road vertex, 0.3 m above it) (ctest -L corpus).
level: /usr/share/games/torcs/tracks/road/street-1/street-1.acc
level_up_axis: y
level_scale: 1.0
frame_rate: 60
duration: 4.0
resolution: [1280, 720]
player: {position: [417.211, 5.02, -36.83], yaw: 0}
camera:
  mode: third_person
  tpc_angle: 20
  tpc_distance: 8
  ic_distance: 60
  ic_look_dir: [1, -1, 1]
  avoidance: smart
timeline:
  - {at: 1.5, screenshot: street_road}
  - {at: 2.0, mode: isometric}
  - {at: 4.0, screenshot: street_iso}
