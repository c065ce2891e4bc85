level: level.glb
frame_rate: 0
duration: 5
timeline: []
