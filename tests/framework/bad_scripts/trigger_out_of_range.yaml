level: level.glb
duration: 5
timeline:
  - {at: 0, right_trigger: 2}
