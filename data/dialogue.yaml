# The knowledge-building dialogue, as data: what an utterance is (its event), what the robot says
# and which state follows. nlp/script.py loads and checks this file against the code; the
# dialogue engine (nlp/dialogue.py) only follows it.
#
# A transition says prompts and goes on:
#   {say: PROMPT or [PROMPT, ...], then: STATE, reprompt: true}
# (without `then` the state stays; `reprompt` asks the state's question again), or it runs an
# action that reasons or teaches (nlp/actions.py):
#   {do: ACTION}
# An action returns an outcome; `actions:` below maps each outcome of each action to a
# transition, and a transition that runs an action may map some outcomes differently for that
# use: {do: ACTION, outcomes: {OUTCOME: TRANSITION}}.
#
# An event is looked up in the state's own `events`, then, in a state that asks a question (one
# with a `prompt`), in `asking`, then in `general`, which handles every event.

start: idle

# What an utterance is, tried in this order: the first whose recogniser (nlp/events.py) holds.
events:
  - unsafe           # harmful, insulting or private (nlp/safety.py): declined, never learned
  - truncated        # cut at the length limit: nothing is learned from it
  - symbols          # not readable, mostly symbols or code
  - empty
  - unclear          # nothing could be read
  - retracted        # "..., no, actually, forget it": what was said is taken back
  - thanks_goodbye   # "Thank you, bye!"
  - thanks           # social formulas (unless they go on with a problem)
  - greeting
  - goodbye
  - why              # social questions
  - how_are_you
  - who_are_you
  - help
  - status
  - another          # "Any other ideas?": after a suggestion, the next one
  - ask_solution     # questions about the robot's knowledge
  - ask_about
  - ask_everything
  - "yes"            # answers (a `yes` with content after it is content)
  - "no"
  - dont_know
  - lesson           # a lesson in one sentence ("When it snows, ..., so wear boots", nlp/oneshot.py)
  - complaint        # a complaint with no content ("It is so annoying")
  - other            # anything else without content
  - lack             # a problem that is a lack ("I can't find my keys", "I don't have one")
  - problem          # content stated as a problem ("I am so hungry", "I dropped my ice cream")
  - unsure           # may be a problem ("I left my umbrella on the bus"): the robot asks
  - advice           # what to do ("Drink hot tea.", "You should wear a coat")
  - negated          # negated content ("I am not freezing")
  - content          # any other content ("By wearing a coat", "I am going out")

# Events the robot raises itself, outside an utterance.
signals:
  - explain_last     # the console's /why
  - adopted          # the body made a suggestion; the dialogue takes it as its own

# A prompt NAME may have a variant NAME_origin, said instead when what it is about is an origin
# (where the problem came from: "My back hurts" <- "I carried heavy bags") rather than a
# consequence (what it leads to), so that the words fit the relation learned (nlp/script.py).
prompts:
  ask_bothered: "Is something bothering you?"
  ask_problem: "So what is the problem?"
  ask_why: "I have no solution for this. I am sorry. I would like to understand, why {problem} is a problem."
  ask_solvable: "Is it possible to solve this?"
  ask_solvable_told: "So {problem} can {effect}. Is it possible to solve this?"
  ask_solvable_known: "I know that {problem} can {effect}, but I do not know how to avoid it. Is it possible to solve this?"
  ask_solvable_origin: "So it comes from {cause}. Is it possible to solve this?"
  ask_solvable_told_origin: "So it comes from {cause}. Is it possible to solve this?"
  ask_why_told_origin: "So it comes from {cause}. I would like to understand, why {problem} is a problem."
  ask_solvable_known_origin: "I know that {problem} can come from {cause}, but I do not know what helps yet. Is it possible to solve this?"
  ask_another: "Is there another way to avoid {cause}?"
  ask_another_origin: "Is there another way to help when it comes from {cause}?"
  ask_solution: "How?"
  learned: "OK, good to know."
  lesson_learned: "So {condition}, {consequence}, and you should {solution}. Thank you, I will remember that."
  lesson_learned_advice: "So {condition}, you can {solution}. Thank you, I will remember that."
  lesson_ask_why: "So {condition}, you can {solution}. I would like to understand, why {problem} is a problem."
  suggest: "In order to avoid {cause}, {you} should {solution}."
  suggest_origin: "If it comes from {cause}, {you} should {solution}."
  suggest_if: "If so, in order to avoid {cause}, {you} should {solution}."
  suggest_if_origin: "If so, and if it comes from {cause}, {you} should {solution}."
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
  clarify: "Sorry, I did not understand that."
  taken_back: "All right, I will not keep that. Tell me if you think of something."
  forgotten: "All right, I have forgotten that, and I will not pass on what you told me about {problem}."
  failed_forget: "I am sorry, I could not forget that just now: {reason}. Please tell a member of staff."
  advice_before_why: "That sounds like a way to solve it, and I will ask about that next. But why is {problem} a problem?"
  ask_is_problem: "Is that a problem for you?"
  check_meaning: "Do you mean like {meaning}?"
  not_a_solution: "I am not sure that is a way to solve it. What could one do about it?"
  clarify_idle: "Sorry, I did not understand that. Could you say it in other words?"
  clarify_symbols: "Sorry, I can only read words, not symbols or code."
  truncated: "That was a long message; I read only the first {limit} characters, so I will not learn from it. Please say it in fewer words."
  why_learning: "I am asking so that I can help the next person who has the same problem."
  nothing_to_explain: "I have not suggested anything yet."
  failed_save: "I am sorry, I could not save that. I cannot remember new things right now: {reason}. Could you tell me again later?"
  failed: "I am sorry, something went wrong inside me ({reason}). Let us go on."
  tell_solution: "{problem_cap} can {effect}. In order to avoid {cause_gerund}, you should {solution}."
  tell_solution_origin: "{problem_cap} can come from {cause_gerund}. If it does, you should {solution}."
  tell_avoid: "In order to avoid {cause_gerund}, you should {solution}."
  tell_avoid_origin: "If it comes from {cause_gerund}, you should {solution}."
  tell_unsolved: "I know that {problem} can {effect}, but I do not know how to avoid it yet."
  tell_unsolved_origin: "I know that {problem} can come from {cause_gerund}, but I do not know what helps yet."
  tell_unknown: "I do not know anything about {topic} yet."
  tell_about: "Here is what I know about {topic}: {facts}."
  tell_nothing: "I have not learned anything yet."
  tell_everything: "I know {count}: {facts}."
  explain_one: "{teacher} told {listener} on {date} that {problem} can {effect}, and that you can {solution} to avoid it."
  explain_two: "{teacher} told {listener} on {date} that {problem} can {effect}, and {solver} told {solver_listener} on {solver_date} that you can {solution} to avoid it."
  explain_one_origin: "{teacher} told {listener} on {date} that {problem} can come from {cause}, and that you can {solution} to keep that from happening."
  explain_two_origin: "{teacher} told {listener} on {date} that {problem} can come from {cause}, and {solver} told {solver_listener} on {solver_date} that you can {solution} to keep that from happening."
  explain_support: "{count} people have confirmed it."
  explain_support_one: "One person has confirmed it."
  decline: "I would rather not pass that on."
  decline_rude: "I would rather not repeat words like that."
  decline_private: "I would rather not keep personal details like phone numbers or addresses, so I will not pass that on."
  decline_limited: "I have learned a lot from you in the last hour, so I will not learn more from you right now. Please tell me again later."
  decline_banned: "I am sorry, I cannot learn from you."
  care: "I am sorry you are going through this. Please talk to someone now: a member of staff here can help, and if anyone is in danger, call the emergency number."

# Which dialogue act each prompt performs (see ../shared/dialogue-suite-format.md).
acts:
  ask_bothered: ask_bothered
  ask_problem: ask_problem
  ask_why: ask_why
  ask_solvable: ask_solvable
  ask_solvable_known: ask_solvable
  ask_solvable_told: ask_solvable
  ask_solvable_origin: ask_solvable
  ask_solvable_told_origin: ask_solvable
  ask_why_told_origin: ask_why
  ask_solvable_known_origin: ask_solvable
  ask_another: ask_solvable
  ask_another_origin: ask_solvable
  ask_solution: ask_solution
  learned: learned
  lesson_learned: learned
  lesson_learned_advice: learned
  lesson_ask_why: ask_why
  suggest: suggest
  suggest_origin: suggest
  suggest_if: suggest
  suggest_if_origin: suggest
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
  clarify: clarify
  taken_back: chat
  forgotten: chat
  failed_forget: apologize
  advice_before_why: ask_why
  ask_is_problem: ask_bothered
  check_meaning: check_meaning
  not_a_solution: clarify
  clarify_idle: clarify
  clarify_symbols: clarify
  truncated: clarify
  why_learning: chat
  nothing_to_explain: chat
  failed_save: apologize
  failed: apologize
  tell_solution: tell
  tell_solution_origin: tell
  tell_avoid: tell
  tell_avoid_origin: tell
  tell_unsolved: tell
  tell_unsolved_origin: tell
  tell_unknown: tell
  tell_about: tell
  tell_nothing: tell
  tell_everything: tell
  explain_one: explain
  explain_two: explain
  explain_one_origin: explain
  explain_two_origin: explain
  explain_support: explain
  explain_support_one: explain
  decline: decline
  decline_rude: decline
  decline_private: decline
  decline_limited: decline
  decline_banned: decline
  care: decline

general:
  unsafe: {do: decline}
  truncated: {say: truncated, reprompt: true}
  symbols: {say: clarify_symbols, reprompt: true}
  empty: {say: clarify_idle}
  unclear: {say: clarify_idle}
  retracted: {do: take_back}
  thanks_goodbye: {say: [welcome, goodbye], then: idle}
  thanks: {say: welcome, then: idle}
  greeting: {say: greet}
  goodbye: {do: goodbye}
  why: {do: explain}
  how_are_you: {say: how_are_you, then: idle}
  who_are_you: {say: who_are_you, then: idle}
  help: {say: help, then: idle}
  status: {say: status, then: idle}
  another: {say: nothing_to_explain}
  ask_solution: {do: answer_question}
  ask_about: {do: answer_question}
  ask_everything: {do: answer_question}
  "yes": {say: chat_ok, then: idle}
  "no": {say: chat_ok, then: idle}
  dont_know: {say: chat_ok, then: idle}
  complaint: {say: ask_bothered, then: ask_bothered}
  lesson: {do: learn_lesson}
  other: {do: consider_statement}
  lack: {do: consider_problem}
  problem: {do: consider_problem}
  unsure: {do: consider_possible_problem}
  advice: {do: consider_statement}
  negated: {say: glad, then: idle}
  content: {do: consider_statement}
  explain_last: {do: explain}
  adopted: {then: suggested}

# In a state that asks a question: what is not understood is asked again.
asking:
  empty: {say: clarify, reprompt: true}
  unclear: {say: clarify, reprompt: true}
  other: {say: clarify, reprompt: true}
  greeting: {say: greet_again, reprompt: true}
  why: {do: explain, outcomes: {nothing: {say: why_learning, reprompt: true}}}
  explain_last: {do: explain, outcomes: {nothing: {say: why_learning, reprompt: true}}}

states:
  idle:
    forgets: true    # entering it forgets the half-learned parts (not the last suggestion)
  ask_bothered:
    prompt: ask_bothered
    events:
      "yes": {say: ask_problem, then: ask_problem}
      "no": {say: no_problem, then: idle}
      dont_know: {say: ask_problem, then: ask_problem}
      complaint: {say: ask_problem, then: ask_problem}
      unsure: {do: consider_problem}
      content: {do: consider_problem}
  ask_is_problem:     # "Is that a problem for you?" about what the person just said
    prompt: ask_is_problem
    events:
      "yes": {do: consider_held_problem}
      "no": {say: no_problem, then: idle}
      dont_know: {say: no_problem, then: idle}
      complaint: {do: consider_held_problem}
      lack: {do: explained_held_problem}      # "I can't pay for anything now.": yes, and why
      problem: {do: explained_held_problem}
      content: {do: yes_explained}            # "Yes, she could fall.": a yes, and why
      advice: {do: advised_held_problem}      # "Put new tips on them.": a yes, and the way
  check_meaning:      # "Do you mean like being cold?": the phrase is close to a known concept
    prompt: check_meaning
    events:
      "yes": {do: accept_meaning}
      "no": {do: consider_held_problem}   # a new problem of its own: the robot asks why
      dont_know: {do: consider_held_problem}
  checked:            # "Do you mean like being cold? If so, ...": a suggestion on a meaning
    events:
      "yes": {do: accept_meaning}         # stored; the suggestion is said again, plainly
      thanks: {do: accept_meaning_thanked}
      thanks_goodbye:
        do: accept_meaning_thanked
        outcomes:
          thanked: {then: idle, say: [welcome, goodbye]}
      "no": {do: consider_held_problem}   # not what it means: a new problem, asked about
      dont_know: {do: consider_held_problem}
      negated: {do: consider_held_problem}
      another: {do: reject_suggestion}
  ask_problem:
    prompt: ask_problem
    events:
      "yes": {say: ask_problem, then: ask_problem}
      "no": {say: no_problem, then: idle}
      dont_know: {say: no_problem, then: idle}
      complaint: {say: ask_problem, then: ask_problem}
      negated: {do: consider_problem}
      unsure: {do: consider_problem}
      content: {do: consider_problem}
      advice: {say: clarify, reprompt: true}
  ask_why:
    prompt: ask_why
    events:
      why: {say: why_learning, reprompt: true}
      "yes": {say: clarify, reprompt: true}
      "no": {say: no_cause, then: idle}
      dont_know: {say: no_cause, then: idle}
      complaint: {say: clarify, reprompt: true}
      problem: {do: learn_cause}
      lack: {do: learn_cause}
      negated: {do: learn_cause}
      unsure: {do: learn_cause}
      content: {do: learn_cause}
      advice: {do: hold_solution}     # a way to solve it: kept for the solution step
      lesson: {do: answer_with_lesson}
  ask_solvable:
    prompt: ask_solvable
    events:
      why: {say: why_learning, reprompt: true}
      "yes": {say: ask_solution, then: ask_solution}
      "no": {say: sympathize, then: idle}
      negated: {say: sympathize, then: idle}   # "Yes, it's not possible.": a no, said so
      dont_know: {say: sympathize_later, then: idle}
      lack: {do: answer_solvable_lack}
      lesson: {do: answer_with_lesson}
      problem: {do: learn_solution}
      unsure: {do: learn_solution}
      content: {do: learn_solution}
      advice: {do: learn_solution}
  ask_solution:
    prompt: ask_solution
    events:
      why: {say: why_learning, reprompt: true}
      "yes": {say: clarify, reprompt: true}
      "no": {say: sympathize_later, then: idle}
      dont_know: {say: sympathize_later, then: idle}
      lack: {say: sympathize_later, then: idle}
      lesson: {do: answer_with_lesson}
      problem: {do: learn_solution}
      unsure: {do: learn_solution}
      content: {do: learn_solution}
      advice: {do: learn_solution}
  suggested:
    events:
      "yes": {say: glad, then: idle}
      "no": {do: reject_suggestion}
      lack: {do: lack_after_suggestion}
      negated: {do: reject_suggestion}
      thanks: {do: confirm_suggestion}
      another: {do: reject_suggestion}
      thanks_goodbye:
        do: confirm_suggestion
        outcomes: {thanked: {say: [welcome, goodbye], then: idle}}

# What follows each outcome of each action (nlp/actions.py declares the outcomes).
actions:
  consider_problem:        # a problem was stated
    suggest: {say: suggest, then: suggested}
    known: {say: ask_solvable_known, then: ask_solvable}   # known, but without a solution
    new: {say: ask_why, then: ask_why}
    told: {say: ask_solvable_told, then: ask_solvable}    # its cause in the same sentence
    told_origin: {say: ask_why_told_origin, then: ask_why} # where it came from: why, still
    check: {say: check_meaning, then: check_meaning}       # close to a known problem
    check_suggest: {say: [check_meaning, suggest_if], then: checked}   # ... with a solution
    not_saved: {say: failed_save}
    unsafe: {do: decline}                                  # never learned or repeated
  consider_statement:      # a statement may still show a known problem
    suggest: {say: suggest, then: suggested}
    known: {say: ask_solvable_known, then: ask_solvable}
    activity: {say: nice_time}                             # "I am going out"
    check: {say: check_meaning, then: check_meaning}
    check_suggest: {say: [check_meaning, suggest_if], then: checked}
    statement: {say: chat_statement}
  consider_possible_problem:   # it may be a problem
    suggest: {say: suggest, then: suggested}
    known: {say: ask_solvable_known, then: ask_solvable}
    ask: {say: ask_is_problem, then: ask_is_problem}
    check: {say: check_meaning, then: check_meaning}
    check_suggest: {say: [check_meaning, suggest_if], then: checked}
  consider_held_problem:   # yes, it is a problem
    suggest: {say: suggest, then: suggested}
    known: {say: ask_solvable_known, then: ask_solvable}
    new: {say: [ask_why], then: ask_why}
    nothing_held: {say: chat_ok, then: idle}
  accept_meaning_thanked:  # thanks for a suggestion on a meaning: stored, and confirmed
    thanked: {say: welcome, then: idle}
    not_saved: {say: failed_save, then: idle}
  accept_meaning:          # yes, the phrase means the known concept: stored, then considered
    suggest: {say: suggest, then: suggested}
    known: {then: ask_solvable, say: ask_solvable_known}
    new: {then: ask_why, say: ask_why}
    nothing_held: {then: idle, say: chat_ok}
    not_saved: {then: idle, say: failed_save}
    unsafe: {do: decline}
  advised_held_problem:    # "Is that a problem for you?" answered with a way to solve it
    held: {say: advice_before_why, then: ask_why}
    nothing_held: {say: chat_ok, then: idle}
  hold_solution:           # a way to solve it, given before the robot asked for one
    held: {say: advice_before_why, then: ask_why}
  learn_cause:             # the answer to "why is it a problem?"
    circular: {say: clarify, reprompt: true}               # the problem as its own cause
    held: {say: advice_before_why, then: ask_why}          # a way to solve it, kept
    not_a_cause: {say: clarify, reprompt: true}            # a question, or another problem
    learned_all: {say: learned, then: idle}                # the way given earlier, too
    not_saved: {say: failed_save}
    suggest: {say: suggest, then: suggested}               # a known cause, with a solution
    learned: {say: ask_solvable, then: ask_solvable}       # an origin, too: "So it comes from..."
    unsafe: {do: decline}                                  # a part the safety screen flags
    # Someone else's trouble of its own ("My husband's wandered off"), taken up instead:
    new: {then: ask_why, say: ask_why}
    told: {say: ask_solvable_told, then: ask_solvable}
    check: {say: check_meaning, then: check_meaning}
    check_suggest: {say: [check_meaning, suggest_if], then: checked}
    known: {say: ask_solvable_known, then: ask_solvable}
  explained_held_problem: &explained  # "Is that a problem for you?" - what it leads to
    suggest: {say: suggest, then: suggested}
    new: {then: ask_why, say: ask_why}                     # a trouble of something else
    told: {say: ask_solvable_told, then: ask_solvable}
    check: {say: check_meaning, then: check_meaning}
    check_suggest: {say: [check_meaning, suggest_if], then: checked}
    known: {say: ask_solvable_known, then: ask_solvable}
    nothing_held: {say: chat_ok, then: idle}
    circular: {say: ask_why, then: ask_why}
    not_a_cause: {say: ask_why, then: ask_why}
    held: {say: advice_before_why, then: ask_why}
    learned_all: {say: learned, then: idle}
    not_saved: {say: failed_save}
    learned: {say: ask_solvable, then: ask_solvable}
    unsafe: {do: decline}
  yes_explained:           # "Is that a problem for you?" - "Yes, <why>": as above
    <<: *explained
    unrelated: {say: chat_statement, then: idle}           # no yes: nothing is stored
  learn_solution:          # the answer to "how?"
    explained: {say: ask_solvable_told, then: ask_solvable}   # after an origin: what it leads to
    suggest: {say: suggest, then: suggested}               # ... a known one, with a solution
    circular: {say: clarify, reprompt: true}
    not_a_solution: {say: not_a_solution, then: ask_solution}   # never stored as one
    not_saved: {say: failed_save}
    learned: {say: learned, then: idle}
    unsafe: {do: decline}
  answer_solvable_lack:    # "Is it possible to solve this?" - "cos I can't do up my skates"
    explained: {say: ask_solvable_told, then: ask_solvable}
    suggest: {say: suggest, then: suggested}
    not_saved: {say: failed_save}
    unsafe: {do: decline}
    sympathize: {say: sympathize, then: idle}            # no way: "I can't, no"
  learn_lesson:            # a lesson in one sentence: committed, then said back
    learned: {say: lesson_learned, then: idle}             # condition, consequence and advice
    learned_advice: {say: lesson_learned_advice, then: idle}   # advice for a known problem
    told: {say: ask_solvable_told, then: ask_solvable}     # a consequence without advice
    ask_why: {say: lesson_ask_why, then: ask_why}          # advice kept; the cause is asked
    not_saved: {say: failed_save, then: idle}
    unsafe: {do: decline}                                  # a part the screen or trust declines
  answer_with_lesson:      # a lesson as the answer to why / how: about this problem, or only an answer
    learned: {say: lesson_learned, then: idle}
    learned_advice: {say: lesson_learned_advice, then: idle}
    told: {say: ask_solvable_told, then: ask_solvable}
    ask_why: {say: lesson_ask_why, then: ask_why}
    not_saved: {say: failed_save, then: idle}
    unsafe: {do: decline}
    cause: {do: learn_cause}                               # about another problem: the answer
    solution: {do: learn_solution}
  decline:                 # harmful, insulting or private: nothing of it is learned
    care: {say: care, then: idle}                          # someone may be in danger
    harmful: {say: decline, then: idle}
    rude: {say: decline_rude, reprompt: true}              # the question stands
    private: {say: decline_private, reprompt: true}
    limited: {say: decline_limited, then: idle}            # the trust policy: nothing stored
    banned: {say: decline_banned, then: idle}
  confirm_suggestion:      # thanks for a suggestion
    thanked: {say: welcome, then: idle}
  lack_after_suggestion:   # "I don't have one" or "I can't find my keys"
    rejects: {do: reject_suggestion}
    new_problem: {do: consider_problem}
  reject_suggestion:
    nothing_suggested: {say: chat_ok, then: idle}
    suggest: {say: suggest, then: suggested}               # the next best one
    ask_another: {say: ask_another, then: ask_solvable}
  take_back:               # "..., scratch that": what was just taught is not kept
    forgotten: {say: forgotten, then: idle}
    kept_nothing: {say: taken_back, then: idle}
    not_saved: {say: failed_forget, then: idle}
  explain:                 # where the last suggestion came from
    nothing: {say: nothing_to_explain}
    taught: {say: explain_one}
    taught_and_solved: {say: explain_two}
    confirmed_once: {say: explain_support_one}
    confirmed: {say: explain_support}
  answer_question:
    know_nothing: {say: tell_nothing}
    everything: {say: tell_everything}
    avoid: {say: tell_avoid}
    chain: {say: tell_solution}
    unknown: {say: tell_unknown}
    unsolved: {say: tell_unsolved}
    about: {say: tell_about}
  goodbye:                 # someone leaving may walk into a known risk (the rain)
    suggest: {say: [suggest, goodbye], then: idle}
    leave: {say: goodbye, then: idle}
