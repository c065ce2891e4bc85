# The corpus: assimp-testmodels' textured FBX sample (an ASCII FBX cube whose texture is
# embedded in fragments), scaled to a 10 m block the player stands on (its top at y = 10 m
# as assimp imports it: a start at 5.05 fell inside the block). A model, not a level: it has
# no floor around it, so level_ground adds the solid ground under it (at y = -0.02 m) the
# player lands on after walking off the block; the corpus test plays a minute of random play
# from here.
level: /usr/share/assimp/models/FBX/embedded_ascii/box_embedded_texture_fragmented.fbx
level_up_axis: y
level_scale: 10.0
level_ground: true
frame_rate: 60
duration: 1.5
resolution: [1280, 720]
player: {position: [0, 10.05, 0], yaw: 0}
camera:
  mode: third_person
  tpc_angle: 35
  tpc_distance: 8
  avoidance: smart
timeline:
  - {at: 1.2, screenshot: box_fbx}
