level: level.glb
duration: 5
timeline:
  - {at: 1, left_stick: [0, 1]}
  - {at: 1, left_stick: [1, 0]}
