# The FZK house: a 60 s walk around Karlsruhe's two-storey IFC sample house (AC14-FZK-Haus.ifc
# from Debian's assimp-testmodels, /usr/share/assimp/models; outside the repository, hence the
# absolute path: install assimp-testmodels, which scripts/install-deps lists). IFC is Z-up and
# in metres: level_up_axis z, level_scale 1. Loaded that way the house stands on its plot:
#   plot (IfcSite): x -3..15, z -13..3, top at y 0 - a 3 m wide path around the house; beyond
#     it there is no ground, so the route keeps the capsule at least 0.5 m inside it;
#   house walls: x 0..12, z -10..0, 2.7 m storey, 6.3 m ridge along z -5; the roof's eaves
#     jut 0.5 m out at 2.9 m on every side;
#   front door: west wall, z -5.5..-4.5 (0.2 m recess); terrace door: south wall, x 5..7.
# Every door leaf and window is modelled closed, so nothing leads inside: the route stays on
# the path, walking along the walls, into both door recesses, backing against the walls
# (the camera behind the player is then inside the house) and around all four corners.
#
# Route (feet positions in m, times in s; yaw 0 looks along +X, 90 along +Z):
#   0     spawn at the south-west corner of the path (-2, 1.5), facing the house (+X);
#   1-2.6   strafe north along the west wall to the front door (z -4.9); walk into its recess;
#   3.8-6.3 turn round, step out and back into the door recess (camera inside the house);
#   7.1-8.7 strafe north to the north-west corner (z -11.1), turn to face north (away);
#   9.5     Y: isometric; 11-13.9 strafe east along the north wall, back against it (z -10.4);
#   14      Y: first person; 16-17.9 strafe to the north-east corner; 18 Y: third person;
#   18.5-25.7 face east, strafe south along the east wall, back against it (x 12.4), on to
#           the south-east corner;
#   25.8-32.6 face the south wall (north), strafe west to the terrace door, walk into its
#           recess, step back, strafe on to the south-west corner; jump;
#   34.5-45.9 walk forward once round the house, turning right at each corner (the camera
#           swings round the corners behind the player), back to the west wall;
#   46.5-49.4 TPC angle down to about 0 deg and up to about 60 deg; 50-51.5 face the west wall
#           and walk into it; 52-53.7 turn round, step away, jump;
#   54.5    Y: isometric (zoomed in 10 m at 55.5); 57.5 Y: first person.
# 18 screenshots. Checked headless (gamecam play scripts/house.yaml --no-render): the feet never
# drop below the plot (y >= 0), and the player walks from 1.0 s on.
level: /usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc
level_up_axis: z
level_scale: 1.0
frame_rate: 60
duration: 60.0
resolution: [1280, 720]
player: {position: [-2.0, 0, 1.5], yaw: 0}
camera:
  mode: third_person
  tpc_angle: 30
  tpc_distance: 8
  ic_distance: 60
  ic_look_dir: [1, -1, 1]
  avoidance: smart
timeline:
  - {at: 0.5, screenshot: house_start}
  - {at: 1.0, left_stick: [-1, 0]}
  - {at: 2.6, left_stick: [0, 1]}
  - {at: 3.2, left_stick: [0, 0]}
  - {at: 3.5, screenshot: house_front_door}
  - {at: 3.8, right_stick: [1, 0], for: 1.0}
  - {at: 5.0, left_stick: [0, 1], for: 0.3}
  - {at: 5.5, left_stick: [0, -1], for: 0.6}
  - {at: 6.3, screenshot: house_backed_to_door}
  - {at: 6.6, left_stick: [0, 1], for: 0.3}
  - {at: 7.1, left_stick: [1, 0]}
  - {at: 8.65, left_stick: [0, 0]}
  - {at: 8.8, right_stick: [1, 0], for: 0.5}
  - {at: 9.5, press: y}
  - {at: 10.5, screenshot: house_nw_corner_iso}
  - {at: 11.0, left_stick: [1, 0]}
  - {at: 12.9, left_stick: [0, -1]}
  - {at: 13.9, left_stick: [0, 0]}
  - {at: 14.0, press: y}
  - {at: 15.0, screenshot: house_north_wall_fp}
  - {at: 15.5, left_stick: [0, 1], for: 0.25}
  - {at: 16.0, left_stick: [1, 0]}
  - {at: 17.875, left_stick: [0, 0]}
  - {at: 18.0, press: y}
  - {at: 18.5, right_stick: [1, 0], for: 0.5}
  - {at: 19.5, screenshot: house_ne_corner}
  - {at: 20.0, left_stick: [1, 0]}
  - {at: 21.65, left_stick: [0, -1]}
  - {at: 22.65, left_stick: [0, 0]}
  - {at: 23.0, screenshot: house_east_wall}
  - {at: 23.5, left_stick: [0, 1], for: 0.25}
  - {at: 24.0, left_stick: [1, 0]}
  - {at: 25.65, left_stick: [0, 0]}
  - {at: 25.8, right_stick: [-1, 0], for: 0.5}
  - {at: 26.5, screenshot: house_se_corner}
  - {at: 27.0, left_stick: [-1, 0]}
  - {at: 28.9, left_stick: [0, 1]}
  - {at: 29.6, left_stick: [0, 0]}
  - {at: 29.8, screenshot: house_terrace_door}
  - {at: 30.2, left_stick: [0, -1], for: 0.3}
  - {at: 30.7, left_stick: [-1, 0]}
  - {at: 32.575, left_stick: [0, 0]}
  - {at: 32.8, press: a}
  - {at: 33.3, screenshot: house_sw_corner}
  - {at: 34.5, left_stick: [0, 1]}
  - {at: 36.8, right_stick: [1, 0], for: 0.5}
  - {at: 38.5, screenshot: house_lap_north}
  - {at: 39.7, right_stick: [1, 0], for: 0.5}
  - {at: 42.15, right_stick: [1, 0], for: 0.5}
  - {at: 43.5, screenshot: house_lap_south}
  - {at: 45.05, right_stick: [1, 0], for: 0.5}
  - {at: 45.9, left_stick: [0, 0]}
  - {at: 46.5, right_stick: [0, 1], for: 0.4}
  - {at: 47.2, screenshot: house_low_angle}
  - {at: 47.5, right_stick: [0, -1], for: 0.8}
  - {at: 48.6, screenshot: house_high_angle}
  - {at: 49.0, right_stick: [0, 1], for: 0.4}
  - {at: 50.0, right_stick: [1, 0], for: 0.5}
  - {at: 50.7, left_stick: [0, 1], for: 0.6}
  - {at: 51.5, screenshot: house_facing_wall}
  - {at: 52.0, right_stick: [1, 0], for: 1.0}
  - {at: 53.2, left_stick: [0, 1], for: 0.3}
  - {at: 53.7, press: a}
  - {at: 54.5, press: y}
  - {at: 55.5, hold: dpad_up, for: 0.4}
  - {at: 56.5, screenshot: house_iso}
  - {at: 57.5, press: y}
  - {at: 59.5, screenshot: house_end_fp}
