# the level file does not exist
level: no_such_level.glb
duration: 5
timeline: []
