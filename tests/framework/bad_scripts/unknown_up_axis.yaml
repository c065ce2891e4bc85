level: level.glb
level_up_axis: x
duration: 5
timeline: []
