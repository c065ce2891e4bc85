level: level.glb
duration: five
timeline: []
