level: level.glb
duration: 0
timeline: []
