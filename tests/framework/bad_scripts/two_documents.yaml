level: level.glb
duration: 5
timeline: []
---
level: other.glb
