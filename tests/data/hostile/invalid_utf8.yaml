name: café ÿþ
sessions: []
