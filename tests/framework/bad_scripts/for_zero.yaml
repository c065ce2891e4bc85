level: level.glb
duration: 5
timeline:
  - {at: 0, hold: a, for: 0}
