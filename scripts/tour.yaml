# The tour: drives the player through every feature of assets/levels/tour.obj and through
# the three camera modes. Draft timing (owner: level helper; the lead tunes it).
#
# The player faces +X (yaw 0) the whole way and moves along lanes by walking forward,
# backward (5 m/s) and strafing (4 m/s, +x on the stick = +Z); each strafe and each backward
# walk ends against a wall (1 m "stopper" walls, the high wall, the perimeter), so small
# speed differences do not throw the route off. See assets/README.md for the coordinates.
level: ../assets/levels/tour.obj
level_up_axis: y
level_scale: 1.0
frame_rate: 60
duration: 72.0
resolution: [1280, 720]
player: {position: [-23, 0, -22], yaw: 0}
camera:
  mode: third_person
  tpc_angle: 30
  tpc_distance: 8
  ic_distance: 60
  ic_look_dir: [-1, -1, -1]
  fpc_offset: [0, 1.5, 0]
  avoidance: smart
timeline:
  - {at: 0.5, screenshot: tour_start}
  # Lane 1 (z = -22), forward: colonnade x -20..-8, tunnel x 0..10, into the 60 deg corner.
  - {at: 1.0, left_stick: [0, 1]}
  - {at: 2.8, screenshot: tour_colonnade}
  - {at: 6.6, screenshot: tour_tunnel}
  - {at: 11.5, left_stick: [0, 0]}           # stopped in the acute corner at x ~26.8
  - {at: 12.0, screenshot: tour_acute_corner}
  - {at: 12.5, left_stick: [0, -1]}          # back out to x ~21
  - {at: 13.7, left_stick: [0, 0]}
  # Strafe to lane 2 (z = -10, stopper wall at z -9.65).
  - {at: 14.0, left_stick: [1, 0]}
  - {at: 17.5, left_stick: [0, -1]}          # lane 2, backward through the low gate at x 14 ...
  - {at: 18.9, screenshot: tour_low_gate}
  - {at: 23.4, screenshot: tour_high_wall}   # ... up to the 4 m wall (x -6)
  - {at: 23.5, left_stick: [1, 0]}           # strafe to lane 3 (stopper at z 4.35)
  # Lane 3 (z = 4): the narrow L corridor (7 m walls), forward to its end wall, then +Z.
  - {at: 27.5, left_stick: [0, 1]}
  - {at: 29.5, screenshot: tour_corridor}
  - {at: 31.0, left_stick: [1, 0]}
  - {at: 32.5, screenshot: tour_corridor_corner}
  # Lane z = 13, backward under the canopy (x -6..2), seen from the isometric camera, to the
  # west perimeter wall.
  - {at: 33.5, left_stick: [0, -1]}
  - {at: 35.0, mode: isometric}
  - {at: 36.0, screenshot: tour_canopy_iso}
  - {at: 37.5, mode: third_person}
  - {at: 42.0, left_stick: [1, 0]}           # strafe to lane 4 (stopper at z 24.35)
  # Lane 4 (z = 24), forward: stairs x -22..-16, bridge x -8..8, terrace, 3 m ledge at x 18.
  - {at: 45.0, left_stick: [0, 1]}
  - {at: 47.1, screenshot: tour_stairs}
  - {at: 50.9, screenshot: tour_bridge}
  - {at: 55.5, left_stick: [0, 0]}           # landed in the east yard at x ~22
  - {at: 56.0, screenshot: tour_ledge}
  - {at: 56.5, left_stick: [0, -1], for: 0.6}  # back towards the ledge face: it blocks the view
  - {at: 58.0, screenshot: tour_under_ledge}
  # The three camera modes: Y cycles third person -> isometric -> first person -> third.
  - {at: 59.0, press: y}
  - {at: 61.0, hold: dpad_up, for: 0.4}       # isometric zoom in 10 m ...
  - {at: 62.0, screenshot: tour_iso}
  - {at: 62.5, hold: dpad_down, for: 0.4}     # ... and out again
  - {at: 63.5, press: y}
  - {at: 65.0, screenshot: tour_first_person}
  - {at: 66.0, press: y}
  # Turn right and back (net zero whatever the turn rate), jump once.
  - {at: 67.5, right_stick: [1, 0], for: 1.0}
  - {at: 69.0, right_stick: [-1, 0], for: 1.0}
  - {at: 70.5, press: a}
  - {at: 71.5, screenshot: tour_end}
