level: level.glb
duration: 5
camera:
  mode: third_person
  tpc_angel: 30
timeline: []
