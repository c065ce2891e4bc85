level: level.glb
duration: 5
camera:
  avoidance: spehre
timeline: []
