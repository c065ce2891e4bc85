# Situation c (thesis fig. 4.1 c): the player walks under a thick block on stilts (x 0..10,
# y 3..9) and out the far side. The camera (5.2 m up) is driven through the block, and when
# the player comes out its far lower corner (x 10, y 3) lies between camera and player. With
# ray avoidance the camera dives under the block first and is then forced up through that
# corner.
level: ../../assets/levels/c_corner.obj
frame_rate: 60
duration: 9.0
resolution: [1280, 720]
player: {position: [-6, 0, 0], yaw: 0}
camera: {mode: third_person, tpc_angle: 30, tpc_distance: 8, avoidance: none}
timeline:
  - {at: 0.5, screenshot: c_before}
  - {at: 1.0, left_stick: [0, 1]}     # 5 m/s: under the block from 2.2 s, out at 4.2 s
  - {at: 3.2, screenshot: c_under}
  - {at: 5.0, screenshot: c_leaving}
  - {at: 5.8, left_stick: [0, 0]}     # at x = 18: the desired camera (x ~11) is past the block
  - {at: 8.5, screenshot: c_settled}
