level: level.glb
duration: 5
