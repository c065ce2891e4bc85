level: level.glb
frame_rate: 59.94
duration: 5
timeline: []
