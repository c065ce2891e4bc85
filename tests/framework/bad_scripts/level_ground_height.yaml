level: level.glb
level_ground: -5.02
duration: 5
timeline: []
