level: level.glb
duration: 5
timeline:
  - {at: 2, press: a}
  - {at: 1, press: b}
