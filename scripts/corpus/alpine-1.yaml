# The corpus: TORCS's alpine-1 road track as Debian's torcs-data packages it (AC3D .acc,
# 31,575 vertices, 1.25 x 1.36 km, y 0-179 m, Y-up, metres; textures in SGI .rgb next to
# the model, some named but not shipped, which warn and keep their material's colour).
# Outside the repository, hence the absolute path: `scripts/install-deps test` installs it.
# The player stands on the road in the valley (a road vertex, 0.3 m above it) and looks
# along it; the shots show the track's far side through the fog (ctest -L corpus).
level: /usr/share/games/torcs/tracks/road/alpine-1/alpine-1.acc
level_up_axis: y
level_scale: 1.0
frame_rate: 60
duration: 4.0
resolution: [1280, 720]
player: {position: [345.043, 122.72, -21.3404], yaw: 0}
camera:
  mode: third_person
  tpc_angle: 20
  tpc_distance: 8
  ic_distance: 60
  ic_look_dir: [1, -1, 1]
  avoidance: smart
timeline:
  - {at: 1.5, screenshot: alpine_road}
  - {at: 2.0, mode: isometric}
  - {at: 4.0, screenshot: alpine_iso}
