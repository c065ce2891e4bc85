level: level.glb
duration: 5
camera:
  tpc_angle: 95
timeline: []
