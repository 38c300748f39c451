name: [unclosed
sessions: {
