level: level.glb
duration: 5
timeline:
  - {at: 0, at: 1, press: a}
