level: level.glb
durration: 5
timeline: []
