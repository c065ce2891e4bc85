# Situation f (thesis fig. 4.1 f): on an open floor (a 10 m thick slab) the player lowers the
# third-person angle with the right stick (78 deg/s): below about -9 deg the camera is under
# the floor, inside the slab. One second at full stick takes 30 deg to -48 deg.
level: ../../assets/levels/f_angle_floor.obj
frame_rate: 60
duration: 8.0
resolution: [1280, 720]
player: {position: [0, 0, 0], yaw: 0}
camera: {mode: third_person, tpc_angle: 30, tpc_distance: 8, avoidance: none}
timeline:
  - {at: 0.5, screenshot: f_before}
  - {at: 1.0, right_stick: [0, 1], for: 1.0}    # angle 30 -> -48 deg
  - {at: 3.0, screenshot: f_under_floor}
  - {at: 5.0, right_stick: [0, -1], for: 1.0}   # and back to 30 deg
  - {at: 7.5, screenshot: f_restored}
