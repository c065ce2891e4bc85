level: level.glb
duration: 5
timeline:
  - {at: 1.0, press: y}
  - {at: 1.01, press: y}
