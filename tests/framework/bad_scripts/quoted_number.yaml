level: level.glb
duration: "5"
timeline: []
