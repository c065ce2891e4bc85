level: level.glb
duration:
timeline: []
