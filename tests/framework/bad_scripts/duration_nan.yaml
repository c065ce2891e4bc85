level: level.glb
duration: .nan
timeline: []
