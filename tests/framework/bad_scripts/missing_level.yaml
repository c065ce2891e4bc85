duration: 5
timeline: []
