# Two robots in the mall: what Max teaches the robot at the entrance, the robot at the exit knows.
#
# Two bodies, each with a mind of its own (named `entrance` and `exit`, as `--robot` names a
# robot), share one knowledge base: a temporary SQLite file, or `--db`/`APPRENTICE_DB` (e.g. a
# PostgreSQL URL). Each body simulates its own part of the mall with the people in it; they run
# in lockstep on one clock. The knowledge base knows nothing yet. At the entrance Max grumbles
# "It is so Annoying." and teaches the robot there, with the seed conversation's very lines,
# that freezing makes one get cold and that wearing a coat avoids it ("OK, good to know.").
# Later, near the exit, Tina says "I am freezing."; the robot at the exit walks up to her and
# answers from what its colleague learned: "In order to avoid getting cold, you should wear a
# coat.", and points her to the Clothes shop. Asked why, it names where that came from: "Max
# told my colleague at the entrance on 4 March 2025 ..." (a robot says "me" for what it learned
# itself). Her thanks confirm the knowledge (support 2), recorded as the exit robot's.
name: two robots
map: ../mall.yaml
weather: sun
day: 2
duration: 75

knowledge: []  # Max teaches it in the scenario

robots:
  - name: entrance
    at: entrance_hall
    yaw: 0
    people: [Max]
    checks:
      - {faced: Max, within: 10}
      - {said_to: Max, matches: "^to Max: .Is something bothering you\\?.$", within: 10}
      - {said_to: Max, matches: "I would like to understand, why freezing is a problem"}
      - {said_to: Max, matches: "OK, good to know", within: 40}
      - {not_said_to: Tina, matches: "."}  # she is at the other end of the mall
  - name: exit
    at: exit_hall
    yaw: 180
    people: [Tina]
    checks:
      - {timeline: heard, matches: 'Tina: "I am freezing."'}
      - {faced: Tina}
      - {said_to: Tina, matches: "In order to avoid getting cold, you should wear a coat\\.",
         within: 60}
      - {said_to: Tina, matches: "buy one at the Clothes shop"}
      - {said_to: Tina, matches: "Max told my colleague at the entrance on 4 March 2025 that freezing can make you get cold"}
      - {said_to: Tina, matches: "You're welcome"}
      - {not_said_to: Max, matches: "."}
      - {knows: {problem: freezing, cause: get cold, solution: wear a coat}, min_support: 2}

people:
  - name: Max
    pronoun: he
    start: [4.8, 0.9]
    yaw: 180
    says:
      - {at: 1, text: "It is so Annoying."}
    # Each reply follows the robot's next sentence to him.
    replies: ["Yes.", "It is freezing.", "I will get cold.", "Yes.", "By wearing a coat."]
    path:
      - {to: [0.8, 4.2], depart: 34, speed: 0.9}
      - {to: [1.2, 6.4], speed: 0.9}
  - name: Tina
    pronoun: she
    start: [14.5, 5.5]
    yaw: -90
    path:
      - {to: [15.8, 1.6], depart: 36, speed: 0.7}
    says:
      - {at: 44, text: "I am freezing."}
    # Her question comes while the robot points; the thanks follow its next sentence.
    replies: ["Why?", "Thank you."]

# Both bodies keep the social rules.
checks:
  - {never_entered_zone: personal}
  - {did_not_move_while_crowded: true}
