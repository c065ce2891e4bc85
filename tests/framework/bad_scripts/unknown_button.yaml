level: level.glb
duration: 5
timeline:
  - {at: 0, press: [a, z]}
