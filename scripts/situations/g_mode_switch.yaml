# Situation g (thesis fig. 4.1 g): the player stands under a pavilion roof (24 x 24 m,
# underside 7 m). The third-person camera is under the roof too; Y switches to isometric,
# whose camera (~60 m away along +(1, 1, 1)) is above the roof: the camera flies up through
# it and then the roof hides the player. Y again: first person, Y again: third person.
level: ../../assets/levels/g_mode_switch.obj
frame_rate: 60
duration: 11.0
resolution: [1280, 720]
player: {position: [0, 0, 0], yaw: 0}
camera: {mode: third_person, tpc_angle: 30, tpc_distance: 8, ic_distance: 60,
         ic_look_dir: [-1, -1, -1], avoidance: none}
timeline:
  - {at: 1.5, screenshot: g_third_person}
  - {at: 2.0, press: y}               # third person -> isometric
  - {at: 2.6, screenshot: g_through_roof}
  - {at: 5.0, screenshot: g_isometric}
  - {at: 6.0, press: y}               # isometric -> first person
  - {at: 8.0, press: y}               # first person -> third person
  - {at: 10.5, screenshot: g_back_to_third}
