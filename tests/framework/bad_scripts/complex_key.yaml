level: level.glb
duration: 5
[a, b]: 1
timeline: []
