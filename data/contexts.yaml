# Context extraction: tags, the words that evoke them, and how statements change the situation.
# Matching uses lemmas, so "raining", "rained" and "rain" all evoke `weather`.

tags:
  weather: [rain, raining, rainy, snow, snowing, snowy, sun, sunny, sunshine, wind, windy, storm, stormy, weather,
    cloud, cloudy, umbrella, fog, foggy, hail, thunder, drizzle, pour, pouring, wet, forecast]
  temperature: [freeze, freezing, cold, chilly, hot, warm, heat, boiling, temperature, cool, coat, jacket, scarf,
    sweater, shiver, sweat, degree, frost, icy]
  going_out: [go out, going out, head out, heading out, leave, leaving, exit, walk home, go home, outside,
    outdoors, step out, go outside, walk out]
  body: [tired, exhausted, sleepy, sick, ill, hurt, ache, headache, pain, cold, fever, dizzy, sleep, rest, sit,
    tooth, stomach, back, leg, foot, feet]
  food_drink: [hungry, starve, starving, food, eat, meal, lunch, dinner, breakfast, snack, sandwich, thirsty,
    drink, water, coffee, tea, juice, restaurant, cafe]
  emotion: [annoying, annoyed, happy, sad, angry, bored, lonely, scared, afraid, upset, hate, love, stressed,
    nervous, frustrated, excited]
  noise: [loud, noisy, noise, quiet, music, sound, earplug, headphones]
  lost_item: [lose, lost, find, missing, key, keys, wallet, phone, bag, purse]
  shopping: [buy, shop, store, sale, price, cheap, expensive, pay]

# Statements about the situation of the day: a lemma in a statement sets a situation key.
# "It is raining" sets weather=rain; a negated one ("It is not raining") does not.
situation:
  weather:
    rain: [rain, raining, rainy, pour, pouring, drizzle]
    snow: [snow, snowing, snowy]
    sun: [sun, sunny, sunshine]
    storm: [storm, stormy, thunder]
    wind: [wind, windy]
  temperature:
    freeze: [freeze, freezing, icy, frost]
    hot: [hot, boiling, heat]

# Words that place a statement indoors: "It's freezing in here" says nothing of the weather.
indoors: [in here, inside, indoors, in the mall, in this mall, in this place, in the shop]

# What people are doing. An activity exposes them to the situations of some contexts.
activities:
  going_out: [go out, going out, head out, heading out, leave, leaving, walk home, go home, step out, go outside,
    walk out, exit, leave the mall, head outside, head home, off outside, off out, off home, pop out,
    pop outside, nip out, nip outside, walk outside, step outside, walk to the car, go to the car]

# A situation in one of these contexts matters to a person only when they do the activity.
exposure:
  weather: going_out
  temperature: going_out

# A situation in one of these contexts matters to everybody who is present.
ambient: [noise]
