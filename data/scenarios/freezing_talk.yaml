# The freezing conversation, held in the mall. Max taught the robot earlier that freezing is a
# problem because one gets cold, and that wearing a coat solves it (pre-taught below, as the
# learning dialogue would store it). Tina, standing a few metres away, says "I am freezing."; the
# robot walks up to her, faces her and answers "In order to avoid getting cold, you should wear a
# coat.", then shows her where coats are sold. Asked what it is doing, it narrates its plan.
# Phase 1: Tina's lines are scripted; the real learning dialogue is wired in later.
name: freezing talk
map: ../mall.yaml
weather: sun
day: 2
duration: 35
robot: {at: entrance_hall, yaw: 0}

knowledge:
  - problem: freezing
    cause: getting cold
    solution: wear a coat
    context: {said: freezing}

people:
  - name: Tina
    pronoun: she
    start: [4.6, 1.0]
    yaw: 90
    says:
      - {at: 2, text: "I am freezing."}
    replies: ["What are you doing?", "Thank you."]

checks:
  - {timeline: heard, matches: "I am freezing"}
  - {timeline: planned, matches: 'approach\("Tina"\), face\("Tina"\)'}
  - {faced: Tina, within: 20}
  - {said_to: Tina, matches: "In order to avoid getting cold, you should wear a coat", within: 20}
  - {said_to: Tina, matches: "I am (pointing|telling)|Then I will"}
  - {said_to: Tina, matches: "buy one at the Clothes shop"}
  - {never_entered_zone: personal}
  - {did_not_move_while_crowded: true}
