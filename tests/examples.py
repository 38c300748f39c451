"""The example conversations of the background, line for line."""

MAX_LINES = ("It is so Annoying.", "Yes.", "It is freezing.", "I will get cold.", "Yes.",
             "By wearing a coat.")
MAX_REPLIES = (
    "Is something bothering you?",
    "So what is the problem?",
    "I have no solution for this. I am sorry. I would like to understand, why freezing is a "
    "problem.",
    "Is it possible to solve this?",
    "How?",
    "OK, good to know.",
)
TINA_REPLY = "In order to avoid getting cold, you should wear a coat."
RAIN_LINES = ("It is raining and I hate it.", "I will get wet.", "Yes.", "Take an umbrella.")
