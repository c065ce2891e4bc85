level: level.glb
duration: 5
timeline:
  - {at: 1, hold: y}
  - {at: 2, press: y}
