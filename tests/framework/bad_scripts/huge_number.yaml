level: level.glb
duration: 1e999
timeline: []
