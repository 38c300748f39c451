# The knowledge-building dialogue, as data: what the robot says and which state follows which
# kind of utterance. Targets are either a state (the robot says that state's prompt) or an
# action (a method of nlp.dialogue.LearningDialogue, written `do: NAME`), which decides itself.
#
# Events, in the order the dialogue tries them for one utterance:
#   unclear, empty              nothing could be read
#   thanks, greeting, goodbye   social formulas
#   why, how_are_you, who_are_you, help, status   social questions
#   ask_solution, ask_about, ask_everything       questions about the robot's knowledge
#   yes, no, dont_know          answers (with content after them, `yes` falls through to content)
#   complaint                   a complaint with no content ("It is so annoying")
#   negated                     a statement with negated content ("I am not freezing")
#   problem                     content stated as a problem ("I am so hungry")
#   advice                      what to do ("Drink hot tea.", "You should wear a coat")
#   lack                        a problem that is a lack ("I can't find my keys", "I don't have one")
#   content                     any other content ("By wearing a coat", "I am going out")
#   other                       anything else
# An event a state does not list is looked up in `general`.

prompts:
  ask_bothered: "Is something bothering you?"
  ask_problem: "So what is the problem?"
  ask_why: "I have no solution for this. I am sorry. I would like to understand, why {problem} is a problem."
  ask_solvable: "Is it possible to solve this?"
  ask_solvable_known: "I know that {problem} can {effect}, but I do not know how to avoid it. Is it possible to solve this?"
  ask_another: "Is there another way to avoid {cause}?"
  ask_solution: "How?"
  learned: "OK, good to know."
  suggest: "In order to avoid {cause}, you should {solution}."
  welcome: "You're welcome."
  glad: "Good to hear."
  greet: "Hello! How can I help you?"
  greet_again: "Hello again!"
  goodbye: "Goodbye! Take care."
  how_are_you: "I am fine, thank you. I am here to learn and to help."
  who_are_you: "I am Apprentice, a robot that learns from people how to solve everyday problems."
  help: "Tell me about a problem, and I will try to help. If I cannot, teach me: I will remember it for the next person."
  status: "I am talking with you and learning."
  chat_ok: "OK."
  chat_statement: "I see."
  nice_time: "Have a nice time!"
  no_problem: "Good. Let me know if I can help."
  no_cause: "That is all right. If you find out why, tell me."
  sympathize: "I am sorry to hear that. I hope it gets better soon."
  sympathize_later: "Never mind. Maybe someone else knows, and then I can tell you."
  nothing_better: "I am sorry, I do not know another way yet."
  clarify: "Sorry, I did not understand that."
  advice_before_why: "That sounds like a way to solve it, and I will ask about that next."
  clarify_idle: "Sorry, I did not understand that. Could you say it in other words?"
  clarify_symbols: "Sorry, I can only read words, not symbols or code."
  truncated: "That was a long message; I read only the first {limit} characters, so I will not learn from it. Please say it in fewer words."
  why_learning: "I am asking so that I can help the next person who has the same problem."
  nothing_to_explain: "I have not suggested anything yet."
  failed_save: "I am sorry, I could not save that because {reason}. Could you tell me again in a moment?"
  failed: "I am sorry, something went wrong inside me ({reason}). Let us go on."
  tell_solution: "{problem_cap} can {effect}. In order to avoid {cause_gerund}, you should {solution}."
  tell_avoid: "In order to avoid {cause_gerund}, you should {solution}."
  tell_unsolved: "I know that {problem} can {effect}, but I do not know how to avoid it yet."
  tell_unknown: "I do not know anything about {topic} yet."
  tell_about: "Here is what I know about {topic}: {facts}."
  tell_nothing: "I have not learned anything yet."
  tell_everything: "I know {count}: {facts}."
  explain_one: "{teacher} told me on {date} that {problem} can {effect}, and that you can {solution} to avoid it."
  explain_two: "{teacher} told me on {date} that {problem} can {effect}, and {solver} told me on {solver_date} that you can {solution} to avoid it."
  explain_support: "{count} people have confirmed it."
  explain_support_one: "One person has confirmed it."

# Which dialogue act each prompt performs (see ../shared/dialogue-suite-format.md).
acts:
  ask_bothered: ask_bothered
  ask_problem: ask_problem
  ask_why: ask_why
  ask_solvable: ask_solvable
  ask_solvable_known: ask_solvable
  ask_another: ask_solvable
  ask_solution: ask_solution
  learned: learned
  suggest: suggest
  welcome: welcome
  glad: chat
  greet: chat
  greet_again: chat
  goodbye: goodbye
  how_are_you: chat
  who_are_you: chat
  help: chat
  status: chat
  chat_ok: chat
  chat_statement: chat
  nice_time: chat
  no_problem: chat
  no_cause: sympathize
  sympathize: sympathize
  sympathize_later: sympathize
  nothing_better: sympathize
  clarify: clarify
  advice_before_why: clarify
  clarify_idle: clarify
  clarify_symbols: clarify
  truncated: clarify
  why_learning: chat
  nothing_to_explain: chat
  failed_save: apologize
  failed: apologize
  tell_solution: tell
  tell_avoid: tell
  tell_unsolved: tell
  tell_unknown: tell
  tell_about: tell
  tell_nothing: tell
  tell_everything: tell
  explain_one: explain
  explain_two: explain
  explain_support: explain
  explain_support_one: explain

general:
  unclear: {do: clarify}
  empty: {do: clarify}
  thanks: {do: thank}
  greeting: {do: greet}
  goodbye: {do: goodbye}
  why: {do: explain}
  how_are_you: {say: how_are_you, then: idle}
  who_are_you: {say: who_are_you, then: idle}
  help: {say: help, then: idle}
  status: {say: status, then: idle}
  ask_solution: {do: answer_question}
  ask_about: {do: answer_question}
  ask_everything: {do: answer_question}
  complaint: {say: ask_bothered, then: ask_bothered}
  problem: {do: consider_problem}
  lack: {do: consider_problem}
  negated: {say: glad, then: idle}
  content: {do: consider_statement}
  advice: {do: consider_statement}
  yes: {say: chat_ok, then: idle}
  "no": {say: chat_ok, then: idle}
  dont_know: {say: chat_ok, then: idle}
  other: {do: consider_statement}

states:
  idle: {}
  ask_bothered:
    prompt: ask_bothered
    events:
      "yes": {say: ask_problem, then: ask_problem}
      "no": {say: no_problem, then: idle}
      dont_know: {say: ask_problem, then: ask_problem}
      complaint: {say: ask_problem, then: ask_problem}
      content: {do: consider_problem}
      other: {do: clarify}
  ask_problem:
    prompt: ask_problem
    events:
      "yes": {say: ask_problem, then: ask_problem}
      "no": {say: no_problem, then: idle}
      dont_know: {say: no_problem, then: idle}
      complaint: {say: ask_problem, then: ask_problem}
      negated: {do: consider_problem}
      content: {do: consider_problem}
      advice: {do: clarify}
      other: {do: clarify}
  ask_why:
    prompt: ask_why
    events:
      why: {say: why_learning, then: ask_why, reprompt: true}
      "yes": {do: clarify}
      "no": {say: no_cause, then: idle}
      dont_know: {say: no_cause, then: idle}
      complaint: {do: clarify}
      problem: {do: learn_cause}
      lack: {do: learn_cause}
      negated: {do: learn_cause}
      content: {do: learn_cause}
      advice: {say: advice_before_why, then: ask_why, reprompt: true}
      other: {do: clarify}
  ask_solvable:
    prompt: ask_solvable
    events:
      why: {say: why_learning, then: ask_solvable, reprompt: true}
      "yes": {say: ask_solution, then: ask_solution}
      "no": {say: sympathize, then: idle}
      dont_know: {say: sympathize_later, then: idle}
      lack: {say: sympathize, then: idle}
      problem: {do: learn_solution}
      content: {do: learn_solution}
      advice: {do: learn_solution}
      other: {do: clarify}
  ask_solution:
    prompt: ask_solution
    events:
      why: {say: why_learning, then: ask_solution, reprompt: true}
      "yes": {do: clarify}
      "no": {say: sympathize_later, then: idle}
      dont_know: {say: sympathize_later, then: idle}
      lack: {say: sympathize_later, then: idle}
      problem: {do: learn_solution}
      content: {do: learn_solution}
      advice: {do: learn_solution}
      other: {do: clarify}
  suggested:
    events:
      "yes": {say: glad, then: idle}
      "no": {do: reject_suggestion}
      lack: {do: lack_after_suggestion}
      negated: {do: reject_suggestion}
