level: level.glb
duration: 5
timeline:
  - {at: 5.5, press: a}
