# Every key of every format people hand us, with a value of the wrong type.
name: 42
description: [not, text]
format: true
version: "1"
triples: {not: a list}
people: 7
sessions: yes
knowledge: {problem: rain}
world: [weather, rain]
map: 3.5
weather: [rain]
day: "two"
duration: forever
robot: here
checks: said_to
locations: [entrance]
connections: {a: b}
shops: [cafe]
exit: [1, 2]
walls: many
distances: 1.2
crowd: true
speed: fast
perception: [range]
fillers: [1, 2, 3]
softeners: no
acknowledgements: {}
synonyms: [a, b]
complaint_words: 1
intensifiers: 2
discomfort: 3
lacks: 4
answers: yes
social: [hi]
pronoun_objects: it
addressee_swaps: [my, your]
max_chars: "500"
code_like: ":-"
tags: weather
situation: rain
indoors: inside
activities: 1
exposure: [weather]
ambient: noise
label: 1
pattern: {}
