level: level.glb
duration: 5
resolution: [1280]
timeline: []
