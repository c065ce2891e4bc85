level: level.glb
duration: 5
camera: {tpc_distance: .inf}
timeline: []
