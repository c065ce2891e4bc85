level: level.glb
duration: 5
timeline:
  - {at: -1, press: a}
