level: .
duration: 5
timeline: []
