level: level.glb
duration: 5
timeline:
  - {at: 0, left_stick: [0, 1.5]}
