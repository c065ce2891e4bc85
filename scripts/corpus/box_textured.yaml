# The corpus: assimp-testmodels' textured glTF 2.0 sample (BoxTextured-glTF, a 1 m cube with
# the Cesium logo in an external PNG), scaled to a 10 m block the player stands on. A model,
# not a level: there is no ground around it, so it has a golden shot and no random play.
level: /usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf
level_up_axis: y
level_scale: 10.0
frame_rate: 60
duration: 1.5
resolution: [1280, 720]
player: {position: [0, 5.05, 0], yaw: 0}
camera:
  mode: third_person
  tpc_angle: 35
  tpc_distance: 8
  avoidance: smart
timeline:
  - {at: 1.2, screenshot: box_textured}
