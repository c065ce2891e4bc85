level: level.glb
timeline: []
