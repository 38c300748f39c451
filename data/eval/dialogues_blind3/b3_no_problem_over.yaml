name: Olga's migraine is over and her lost bag was found; nothing to learn
sessions:
  - speaker: Olga
    turns:
      - say: Good morning!
        expect: {act: chat}
      - say: I had a terrible migraine this morning but it's gone now, thank God.
        expect: {not_act: [ask_why, ask_solvable, learned, suggest]}
      - say: No worries about my bag either, I've found it.
        expect: {not_act: [ask_why, ask_solvable, learned, suggest]}
      - say: I've got loads of time today, so I'm just browsing.
        expect: {not_act: [ask_why, learned, suggest]}
      - say: Thanks, see you!
        expect: {act: [goodbye, welcome], not_act: [ask_why, learned]}
expect_no_knowledge:
  - {problem: migraine}
  - {problem: I had a terrible migraine}
