level: level.glb
duration: !!float 5
timeline: []
