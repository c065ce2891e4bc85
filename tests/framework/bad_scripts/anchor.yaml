level: level.glb
duration: 5
player: &start {yaw: 0}
timeline: []
