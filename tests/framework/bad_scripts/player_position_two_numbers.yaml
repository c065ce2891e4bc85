level: level.glb
duration: 5
player:
  position: [1, 2]
timeline: []
