level: level.glb
duration: 5
timeline:
  - {at: 0.51, hold: a, for: 0.001}
