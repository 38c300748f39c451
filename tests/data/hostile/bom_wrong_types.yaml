name: [1, 2]
sessions: 7
format: {}
