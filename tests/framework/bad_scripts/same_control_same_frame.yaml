level: level.glb
duration: 5
timeline:
  - {at: 0.501, hold: b}
  - {at: 0.51, release: b}
