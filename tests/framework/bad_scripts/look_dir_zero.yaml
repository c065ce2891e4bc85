level: level.glb
duration: 5
camera: {ic_look_dir: [0, 0, 0]}
timeline: []
