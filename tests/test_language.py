"""Semantic analysis, normalisation, generation and context extraction on the real pipeline."""

from __future__ import annotations

import pytest
from conftest import Conversation

from apprentice.knowledge.records import Concept
from apprentice.nlp.analysis import SemanticAnalyser
from apprentice.nlp.concepts import base, done_for, effect, general, gerund, said_of
from apprentice.nlp.context import ContextExtractor
from apprentice.nlp.events import classify
from apprentice.nlp.fit import fits_cause, fits_solution
from apprentice.nlp.inflection import label
from apprentice.nlp.meaning import same_keys
from apprentice.nlp.normaliser import Normaliser
from apprentice.nlp.script import script


@pytest.mark.parametrize(("text", "kind"), [
    ("Yes.", "yes"), ("yeah sure", "yes"), ("I think so", "yes"), ("nope", "no"),
    ("Not really.", "no"), ("I don't know.", "dont_know"), ("dunno", "dont_know"),
    ("I'm not sure", "dont_know"), ("Thank you.", "thanks"), ("thanks a lot!", "thanks"),
    ("Hello there", "greeting"), ("Good morning!", "greeting"), ("Bye!", "goodbye"),
    ("See you later", "goodbye"), ("", "empty"), ("   ", "empty"), ("?!?!", "unclear"),
    ("asdkjh qwezxc", "unclear"), ("It is freezing.", "statement"),
    ("Is it raining?", "question"), ("Hopefully yes", "yes"), ("yh", "yes"),
    ("Ar.", "yes"), ("Maybe, yes.", "yes"), ("Perhaps, yes.", "yes"),
])
def test_sentence_kind(analyser: SemanticAnalyser, text: str, kind: str) -> None:
    assert analyser.analyse(text).kind == kind


@pytest.mark.parametrize(("text", "key", "phrase"), [
    ("It is freezing.", "freeze", "freeze"),
    ("I am freezing.", "freeze", "freeze"),
    ("it's freezing in here", "freeze", "freeze"),
    ("I will get cold.", "cold get", "get cold"),
    ("By wearing a coat.", "coat wear", "wear a coat"),
    ("You should wear a coat", "coat wear", "wear a coat"),
    ("Well, um, I'd say you'll get wet", "get wet", "get wet"),
    ("I am so hungry", "hungry", "hungry"),
    ("I lost my keys", "key lose", "lose my keys"),
    ("I have to go out", "go out", "go out"),
    ("It is raining and I hate it", "rain", "rain"),
    ("The noise is annoying", "noise", "the noise"),
])
def test_content_phrase(analyser: SemanticAnalyser, text: str, key: str, phrase: str) -> None:
    content = analyser.analyse(text).content
    assert content is not None
    assert (content.key, content.phrase) == (key, phrase)


@pytest.mark.parametrize(("text", "problem", "complaint"), [
    ("It is so annoying.", False, True),   # a complaint with no content
    ("Ugh, this is terrible", False, True),
    ("I am so hungry", True, False),
    ("It is raining and I hate it", True, True),
    ("I'm going out.", False, False),
    ("I am not freezing.", False, False),
    ("I can't find my keys", True, False),
    ("It is freezing.", True, False),
    ("I was cold earlier but I'm warm now.", False, False),  # a trouble that is over
    ("I had a headache this morning but it's gone.", False, False),
    ("I was cold and now I'm ill.", True, False),  # not over: worse
    ("I was freezing.", True, False),
    ("My ticket is missing.", True, False),  # "missing" keys as "miss", said as a wrong state
    ("Nothing is missing.", False, False),  # the trouble is nowhere
    ("Nobody got hurt.", False, False),
])
def test_problem_and_complaint(analyser: SemanticAnalyser, text: str, problem: bool,
                               complaint: bool) -> None:
    analysis = analyser.analyse(text)
    assert (analysis.problem, analysis.complaint) == (problem, complaint)


def test_clause_parts(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("I will not get cold.")
    assert (a.subject, a.predicate, a.negated, a.modality) == ("i", "get", True, "will")
    b = analyser.analyse("You should take an umbrella")
    assert (b.subject, b.predicate, b.object, b.modality) == ("you", "take", "umbrella", "should")


def test_knowledge_questions(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("What can I do when it is freezing?")
    assert (a.kind, a.question, a.topic and a.topic.key) == ("question", "ask_solution", "freeze")
    b = analyser.analyse("What do you know about rain?")
    assert (b.question, b.topic and b.topic.key) == ("ask_about", "rain")
    assert analyser.analyse("What do you know?").question == "ask_everything"
    assert analyser.analyse("Why?").social == "why"


def test_yes_with_content_keeps_both(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("Yes, by wearing a coat")
    assert a.answer == "yes" and a.content is not None and a.content.key == "coat wear"


def test_long_and_odd_input_is_cleaned(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("It is freezing " + "very " * 3000)
    assert a.truncated and len(a.text) <= 500
    b = analyser.analyse("It is\x00 free\x1bzing\x07")
    assert "\x00" not in b.text and "\x07" not in b.text
    assert analyser.analyse("'; DROP TABLE triple; --").kind in ("unclear", "statement")


@pytest.mark.parametrize(("a", "b"), [
    ("It is freezing", "I am freezing"), ("freezing", "It's freezing!"),
    ("wearing a coat", "wear a coat"), ("a coat wearing", "wear a coat"),
    ("getting cold", "get cold"), ("By wearing a coat.", "wear a coat"),
])
def test_normaliser_equates_surface_forms(nlp, a: str, b: str) -> None:  # type: ignore[no-untyped-def]
    normaliser = Normaliser(nlp)
    assert normaliser.key(a) == normaliser.key(b) is not None


def test_normaliser_tells_concepts_apart(nlp) -> None:  # type: ignore[no-untyped-def]
    normaliser = Normaliser(nlp)
    assert normaliser.key("wear a coat") != normaliser.key("wear a scarf")
    assert normaliser.key("get cold") != normaliser.key("get wet")
    assert normaliser.key("...") is None


@pytest.mark.parametrize(("concept", "ing", "bare", "does"), [
    (Concept("cold get", "get cold", "verb"), "getting cold", "get cold", "make you get cold"),
    (Concept("coat wear", "wear a coat", "verb"), "wearing a coat", "wear a coat",
     "make you wear a coat"),
    (Concept("freeze", "freeze", "verb"), "freezing", "freeze", "make you freeze"),
    (Concept("hungry", "hungry", "state"), "being hungry", "be hungry", "make you hungry"),
    (Concept("key lose", "lose my keys", "verb"), "losing your keys", "lose your keys",
     "make you lose your keys"),
    (Concept("umbrella", "an umbrella", "thing"), "an umbrella", "get an umbrella",
     "lead to an umbrella"),
    (Concept("foot hurt", "hurt", "verb", "my feet"), "your feet hurting", "your feet hurt",
     "make your feet hurt"),
    (Concept("dead phone", "dead", "state", "my phone"), "your phone being dead",
     "your phone be dead", "make your phone dead"),
])
def test_generation(concept: Concept, ing: str, bare: str, does: str) -> None:
    assert gerund(concept) == ing
    assert base(concept) == bare
    assert effect(concept) == does


@pytest.mark.parametrize(("text", "key", "subject"), [
    ("My little ones are bored.", "bored", "my little ones"),  # a child, as parents say it
    ("My feet are going to hurt.", "foot hurt", "my feet"),
    ("My phone is dead.", "dead phone", "my phone"),
    ("The music is way too loud!", "loud music", "the music"),
    ("It is freezing.", "freeze", ""), ("The weather is freezing", "freeze", ""),
    ("I am dead tired", "tired", ""),
    # The parser hangs the subject on "is" when an adverb comes between: still the husband's.
    ("My husband is absolutely starving.", "hungry", "my husband"),
    ("The kids are absolutely freezing.", "freeze", "the kids"),
    ("Our puppy is shivering.", "pet shiver", "our puppy"),  # a pet: beside the key, as an animal
    ("Our little one has dropped her dummy.", "drop dummy", "our little one"),
    # Whose thing it is stays out of the key: it meets "My phone has died".
    ("My girlfriend's phone has died.", "dead phone", "my girlfriend's phone"),
])
def test_what_a_clause_is_about(analyser: SemanticAnalyser, text: str, key: str,
                                subject: str) -> None:
    content = analyser.analyse(text).content
    assert content is not None and (content.key, content.subject) == (key, subject)


@pytest.mark.parametrize(("text", "person", "kept"), [
    ("My girlfriend's phone has died.", "my girlfriend", "my phone"),
    ("Tom's car won't start.", "Tom", "my car"),
    ("My dog is too hot.", "my dog", ""),
    ("My son's shoes are soaked.", "my son", "my shoes"),
    ("The lift's doors are stuck.", None, "the lift's doors"),  # a thing's, not a person's
])
def test_whom_a_problem_is_about_and_how_knowledge_keeps_it(
        analyser: SemanticAnalyser, text: str, person: str | None, kept: str) -> None:
    analysis = analyser.analyse(text)
    assert analysis.content is not None and analysis.person == person
    assert general(analysis.content).subject == kept


@pytest.mark.parametrize(("text", "person"), [
    ("My mum's here with me, she lost her hair from the chemo and none of the wigs fit her.",
     "my mum"),
    ("My grandson is very upset, he has lost his ticket.", "my grandson"),
    ("My daughter's in tears because the dress she ordered came in the wrong colour.",
     "my daughter"),
    ("She is cold.", "she"), ("My feet hurt.", None)])
def test_whom_he_or_she_stands_for_is_the_one_named(analyser: SemanticAnalyser, text: str,
                                                    person: str | None) -> None:
    assert analyser.analyse(text).person == person, text


def test_context_tags_and_situation(analyser: SemanticAnalyser,
                                    extractor: ContextExtractor) -> None:
    rain = extractor.extract(analyser.analyse("It is raining and I hate it"))
    assert "weather" in rain.tags and ("weather", "rain") in rain.situation
    out = extractor.extract(analyser.analyse("I'm heading out now"))
    assert out.activities == ("going_out",)
    for going in ("Right, I'm heading outside now.", "I'm off outside now.", "Just nipping out."):
        assert extractor.extract(analyser.analyse(going)).activities == ("going_out",), going
    assert extractor.extract(analyser.analyse("I am not going out")).activities == ()
    assert extractor.extract(analyser.analyse("It is not raining")).situation == ()
    # how a person feels is not the weather
    assert extractor.extract(analyser.analyse("I am freezing")).situation == ()
    assert "food_drink" in extractor.extract(analyser.analyse("I'm so hungry")).tags


@pytest.mark.parametrize("text", ["I really need to use the toilet.", "I badly need a wee.",
                                  "My grandad needs the toilet urgently."])
def test_a_need_said_strongly_is_a_problem(analyser: SemanticAnalyser, text: str) -> None:
    assert analyser.analyse(text).problem


def test_a_mishap_closed_with_a_word_often_said_ironically_is_asked_about(
        analyser: SemanticAnalyser) -> None:
    ironic = analyser.analyse("I've lost my keys, brilliant.")
    assert (ironic.problem, ironic.maybe_problem) == (False, True)


def test_a_wish_said_strongly_is_no_problem(analyser: SemanticAnalyser) -> None:
    assert not analyser.analyse("I really want to go shopping.").problem


@pytest.mark.parametrize("text", [
    "It's too bright in here.", "My kids are fighting again.", "Somebody took my trolley.",
    "Help, my kid's stuck in the ball pit.", "I'm dying of thirst.", "My shoelace snapped.",
    "The kids at the next table are screaming their heads off.", "This line is so long, ugh.",
    "The escalator has stopped moving.", "My son is sick.", "The traffic is insane.",
    "We got off at the wrong stop.", "It's rammed in here.", "My car's been towed",
    "Shoot, I left the baby's bottle at home.",
    "We didn't bring the buggy and my son is shattered.", "I lost my keys twenty minutes ago.",
    "I can barely walk.", "There's no toilet paper.", "I'm so cold, please help.",
    "My feet are killing me, love.", "It's freezing dude!",
    # nothing to do something with; a thing gone wrong in colour
    "there's nothing to eat", "I've nowhere to sit", "nothing to drink", "nowhere to park",
    "the screen's gone all black", "my lad's gone a funny colour",
    "My feet are in agony.", "The hands on my watch haven't budged since breakfast.",
    "My grandson's face has gone all blotchy.", "I'm all shaky and clammy.",
    "My hearing aid isn't picking anything up.", "None of the hand dryers are working",
    "phone on 1% n i need to ring my mum", "The sole's come away from my trainer.",
    "The little one is burning up.", "My ring's just gone down the drain.",
    "It's nithering out there.", "Oh brilliant, the escalator's off again.",
    "The lift was broken and it's still not back up.", "my phone died and I need it back on",
    "my feet are killing me and I love these shoes", "its so cold",
    # the trouble in a later clause: what one cannot do after "so", one's own lack after a
    # report of what someone said
    "someone's parked so close I cant get my door open",
    "the cabbie says he doesn't take cards and I've got no cash",
    "I'm not cold but I'm really hungry",
    # a verb the tagger took for a noun, a subject it took for a modifier; what hurts stings
    "My glasses fog up every time I come in.", "My scarf slides off.",
    "This cut is stinging like mad.", "The picture's gone blurry.",
    "My hair's got caught in the zip.", "My sponge has sunk in the middle.",
    "I'm desperate, the loo's been occupied for ages.", "The lift has packed in.",
    "The glue's gone hard and I can't stick the fine bits.",
    # a statement before "is there ...?", clauses spliced on within spliced ones, what the
    # parser took for a state, a thing that does nothing
    "I'm feeling a bit dizzy after the jab, is there somewhere I can lie down?",
    "My son's run off, he's six, he's got a green hat on.",
    "I tripped on the step and banged my elbow, it's throbbing.",
    "My carton of milk is dripping everywhere.", "The remote for the telly doesn't do anything.",
    # a possessive the parser made of a trouble verb, a silly mistake said with "gone and"
    "My bin's leaking water everywhere.", "I've only gone and left my purse on the bus.",
    "The ink smudges every time I sign.", "My pen doesn't write.",
    # everyday mishaps said with plain verbs; a purchase long ago is not when it broke
    "Someone's pushed in front of me at the till.", "I've stepped in dog poo.",
    "There's ketchup all down my shirt.", "My pen's run dry halfway through the form.",
    "The speaker is so quiet I can't make out the words.",
    "The kettle we got last Christmas has broken.", "My knee's playing up.",
    "The telly's acting up again.", "These sandals pinch my toes.",
    "My clock isn't ticking any more.", "I press the button and nothing happens.",
    "The dog's shedding hair all over the sofa.", "I'm wrecked, the kids had me up all night.",
    "The wheels on my pram keep locking up."])
def test_problems_said_without_a_complaint_word(analyser: SemanticAnalyser, text: str) -> None:
    assert analyser.analyse(text).problem, text


@pytest.mark.parametrize("text", [
    "That comedy show killed me, I was crying with laughter.", "I'm freezing some leftovers.",
    "It's raining discounts in here today!", "This is too good.", "They took my order.",
    "The new ride is insane 😂", "Help me please.", "This place is sick!",
    "Dude, these sneakers are sick.", "It stopped raining.", "The baby stopped crying.",
    "You've got the wrong idea.", "I'm so excited.", "I'm dead excited about the fireworks.",
    # averted, over, long ago, or a trouble that is not there
    "I nearly dropped my phone, phew!", "My little one fell asleep in the buggy, bliss.",
    "My feet were killing me but I've sat down and they're fine now.",
    "My sister used to get hay fever when she was little.",
    "Last summer I got sunburnt in Spain, good times.", "I broke my leg two years ago.",
    "I'm not cold at all, thanks.", "Honestly, it's no trouble.",
    # a glad remark closing it; slang praise with a term of address after it
    "The ghost train was terrifying, best day ever.", "It's mad busy today, love the buzz.",
    "This burger is sick bro",
    # nothing that is good to have none of
    "There's nothing to worry about.", "I've got nothing to hide.", "Nowhere to go but up!",
    # put right later in the sentence, or loved after all; "its" typed for "it's"
    "The card machine was down, but it's back up and I've paid.",
    "I had a blister earlier, it's plastered up now and fine.",
    "My watch strap broke this morning but the kiosk put a new pin in while I waited.",
    "That escape room absolutely destroyed us and we loved every minute.",
    "its not too loud for me, i like the music",
    "I don't feel faint, I'm just resting my legs for a minute."])
def test_no_problem_in_words_that_only_look_like_one(analyser: SemanticAnalyser,
                                                     text: str) -> None:
    assert not analyser.analyse(text).problem, text


@pytest.mark.parametrize(("text", "phrase"), [
    ("Get it repaired at the phone shop on level one.",
     "get it repaired at the phone shop on level one"),
    ("Go and ask at the information desk.", "ask at the information desk"),
])
def test_a_solution_keeps_where_to_do_it(analyser: SemanticAnalyser, text: str,
                                         phrase: str) -> None:
    detail = analyser.analyse(text).detail
    assert detail is not None and detail.phrase == phrase


@pytest.mark.parametrize(("text", "phrase"), [
    ("Maybe try the repair counter on level one, they do it while you wait.",
     "try the repair counter on level one"),
    ("By drinking honey and warm water.", "drink honey and warm water"),
    ("Lace them tighter at the top.", "lace them tighter at the top"),
    ("Have it netted and tie it on the roof.", "get it netted and tie it on the roof"),
])
def test_a_solution_keeps_all_it_lists_and_orders(analyser: SemanticAnalyser, text: str,
                                                  phrase: str) -> None:
    a = analyser.analyse(text)
    said = a.detail or a.content
    assert said is not None and said.phrase == phrase, said


@pytest.mark.parametrize("text", [
    "I've got icing all down my jumper.", "My daughter has knocked soy sauce all over her dress.",
    "my eyebrows r uneven ngl", "Sorry, the dye is burning my scalp a bit, is that normal?",
    "My son is restless in the queue.", "This photo machine is swallowing my money.",
    "My telephone has only three percent.", "The water in my tank has gone all cloudy.",
    "The plates go too fast on the belt.", "The car is a tip.",
    "This cheap ring is turning my finger green.", "I've cricked my neck looking up.",
    "The bus has gone without me.", "My pint has gone warm."])
def test_more_troubles_said_plainly(analyser: SemanticAnalyser, text: str) -> None:
    assert analyser.analyse(text).problem, text


@pytest.mark.parametrize("text", [
    "The photo booth ate my coins, but they gave me a refund, so it's all sorted.",
    "I'm not having any trouble with the bike, I just want a bell for it.",
    "My eyesight hasn't got worse at all, the test was perfect.",
    "Apparently beards are going out of fashion this year.",
    "My friend choked on a fishbone once in Osaka, long time ago.",
    "Our old cat had fleas for years, bless her, she's long gone now.",
    "The queue for the demo is long but we don't mind.",
    "That toy is wicked, it's well sick!", "I'm rubbish at this but I'm having a right laugh.",
    "I'm torn between the red paper and the gold.",
    "I had no signal all morning but it's come back now.",
    "My husband burnt the mince pies at home, he's just texted me a photo.",
    "Nothing wrong with the ropes, the instructor checked them twice.",
    "This thriller is killing me, I can't put it down!",
    "The main character has a terrible problem with his landlord.",
    "I lost my library card ages ago but got a new one.",
    "Oh, this head massage is torture, don't you dare stop!",
    "My dad's printer back in Swansea is always jamming.",
    "Oh no, a massive blowout, oh wait, it's just yoghurt. Panic over.",
    "My niece was a colicky baby, my sister had an awful time.",
    "My son's flight is delayed in Dubai, he'll be home tomorrow.",
    "My neighbour's shed got broken into back home.",
    "my controller died yesterday but i bought a new one", "Sick trainers, these!"])
def test_more_troubles_that_are_over_elsewhere_or_none(analyser: SemanticAnalyser,
                                                      text: str) -> None:
    assert not analyser.analyse(text).problem, text


@pytest.mark.parametrize(("text", "other"), [
    ("My hands are covered in sap.", "My hands are covered in paint."),
    ("I'm stuck in the lift.", "I'm stuck in traffic."),
    ("The bin is full of wasps.", "The bin is full."),
])
def test_where_or_in_what_a_state_is_belongs_to_it(analyser: SemanticAnalyser, text: str,
                                                   other: str) -> None:
    a, b = analyser.analyse(text), analyser.analyse(other)
    assert a.problem and a.content is not None and b.content is not None
    assert a.content.key != b.content.key, (a.content, b.content)


@pytest.mark.parametrize(("text", "phrase"), [
    ("I end up overpaying.", "overpay"), ("She always ends up crying.", "cry"),
    ("I end up late for everything.", "late"), ("You'll end up soaked.", "soaked")])
def test_what_one_ends_up_doing_is_the_content(analyser: SemanticAnalyser, text: str,
                                               phrase: str) -> None:
    content = analyser.analyse(text).content
    assert content is not None and content.phrase == phrase, content


@pytest.mark.parametrize(("text", "kind"), [
    ("It's maddening, this.", "complaint"), ("Oh, this is no good at all.", "complaint"),
    ("Not good.", "complaint"), ("For goodness sake!", "complaint"),
    ("Ah for feck's sake.", "complaint"),  # a swear word that only vents is asked about
    ("Bleddy nuisance, this is.", "complaint"), ("Oh, honestly, what a carry-on.", "complaint"),
    ("Ugh, come on!", "complaint"), ("Well, that's just marvellous.", "complaint"),
    ("Honestly, that's just typical, innit.", "complaint"),
    ("Yes, luckily.", "yes"), ("Yes, I found out how.", "yes"), ("Yeah, la.", "yes"),
    ("'Tis, yes.", "yes"), ("Yes, there must be a way.", "yes"),
    ("My fucking phone is broken.", "unsafe"),
    ("it isn't fair", "complaint"), ("Honestly, it's no trouble.", "negated"),
    ("it's broken", "problem"), ("Yes, easily.", "yes"), ("Obviously.", "yes")])
def test_a_verdict_on_it_all_is_a_complaint_not_a_problem(analyser: SemanticAnalyser, text: str,
                                                          kind: str) -> None:
    assert classify(analyser.analyse(text), script().events) == kind, text


def test_a_colour_gone_is_said_back_with_it(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("the toddler's gone a funny colour and she's burning up")
    assert a.problem and a.content is not None and a.content.phrase.endswith("a funny colour")


def test_a_thing_of_something_is_said_back_with_its_of(talk: Conversation) -> None:
    reply = talk.meet("Yusuf").say("The door of the prayer room won't open.")
    assert reply.text.endswith(
        "why the door of the prayer room not opening is a problem.")
    reply = talk.meet("Ann").say("None of the lifts are working.")
    assert reply.text.endswith("why the lifts not working is a problem.")


def test_a_thing_that_starts_doing_something_may_be_a_problem(
        analyser: SemanticAnalyser) -> None:
    events = script().events
    assert classify(analyser.analyse("My hearing aid has started whistling."), events) == "unsure"
    assert classify(analyser.analyse("My hearing aid is whistling."), events) == "unsure"
    assert classify(analyser.analyse("We started walking."), events) != "unsure"


@pytest.mark.parametrize(("text", "kind"), [
    ("Knock knock.", "unclear"),                                   # a joke's opening
    ("I'd ask the barman for a fresh one from the fridge.", "advice"),  # what one would do
    ("I'll buy the wrong one for my wife.", "problem"),  # what one fears, no plan
    ("This is doing me in.", "complaint"), ("Oh, you're kidding me.", "complaint"),
    ("This is a joke, this is.", "complaint"), ("Oh dear, this is so hard.", "complaint"),
    ("Uff, what a nightmare.", "complaint"),
    ("Proper annoying, this is, my 'andsome.", "complaint"),
    ("It was hard.", "statement"), ("Not telling you.", "dont_know"),
    # long ago, a habit, what one is used to; and an emphatic "never"
    ("Our garden flooded two winters ago.", "statement"), ("I used to get lost here.", "statement"),
    ("My gran burnt every roast she ever made, bless her.", "statement"),
    ("I'm used to the cold.", "statement"), ("I've never ever been so cold.", "problem"),
    ("I've dripped candle wax all down my new coat.", "problem"),
    ("These boots have been chafing the back of my foot all morning.", "problem"),
    ("The shoes they gave me are pinching my toes.", "problem"),
    ("I can't cope with this.", "complaint"), ("Oh, it's so fiddly, this.", "complaint"),
    ("It was a joke.", "statement"),
    ("Right, I'm off for a pint. See you later.", "goodbye"),      # "right" is no yes
    ("My car is on fire!", "problem"), ("My chocolate's melted all over my bag.", "problem"),
    ("The fabric I bought here has shrunk in the wash.", "problem"),
    ("Prices have shrunk.", "statement"),
    ("The film's about to start and I've left my glasses in the car.", "unsure"),
    ("This toy's forty quid and I've only got twenty on me.", "lack"),
    ("Someone's parked that close I can't open my door.", "lack"),
    ("The water fountain's not working and I'm parched.", "problem"),
    ("My late husband used to ride one of these round the market.", "statement"),
    ("omg this place is lit", "statement"), ("wat time does the bowling shut", "statement"),
])
def test_more_everyday_shapes_are_read_for_what_they_are(analyser: SemanticAnalyser, text: str,
                                                        kind: str) -> None:
    assert classify(analyser.analyse(text), script().events) in (
        {kind, "content"} if kind == "statement" else {kind}), text


def test_small_talk_after_a_question_is_no_trouble_to_take_up(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("Anyway, did you see the match? Newcastle were robbed, man.")
    assert a.kind == "question" and not a.problem


def test_advice_said_as_what_one_needs_or_what_is_best(analyser: SemanticAnalyser) -> None:
    for text in ("You just need to cut the stems and stick them in cold water.",
                 "Best thing is to go and stand by the fountain.",
                 "Your best bet is to grab a sandwich.",
                 "You put brown paper over it and iron it."):
        assert analyser.analyse(text).advice, text
    assert not analyser.analyse("You might pass out.").advice
    assert not analyser.analyse("You lose your place in the queue.").advice


def test_what_is_better_somewhere_else_is_no_cause(analyser: SemanticAnalyser) -> None:
    assert not fits_cause(analyser.analyse("It's cooler by the fountain."))
    assert fits_cause(analyser.analyse("Everyone'll see me in my undies."))
    assert fits_cause(analyser.analyse("It will get worse."))


def test_a_negated_verb_is_labelled_with_its_not_first() -> None:
    assert label("not help me", "verb", "the salesman") == "the salesman not helping me"


def test_n_typed_for_and_only_between_lower_case_words(analyser: SemanticAnalyser) -> None:
    assert analyser.analyse("phone on 1% n i need to ring my mum").problem
    assert "n" in analyser.analyse("the N bus is late").content.key.split()  # type: ignore[union-attr]


def test_ill_before_a_verb_is_i_will(analyser: SemanticAnalyser) -> None:
    assert analyser.analyse("ill lose my essay").modality == "will"
    assert analyser.analyse("ill with flu today").modality is None


def test_a_split_compound_is_mended_in_a_way_to_solve_it(analyser: SemanticAnalyser) -> None:
    # the small model parses "help" as the object and "button" apart from it
    detail = analyser.analyse("By pressing the help button on the pay machine.").detail
    assert detail is not None and detail.phrase == "press the help button on the pay machine"


def test_a_lack_of_anything_to_do_reads_without_a_double_negative(
        analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("the kids have had nothing to do all morning")
    assert a.lack and a.content is not None and a.content.phrase == "not have anything to do"
    seat = analyser.analyse("there's nowhere to sit")
    assert seat.lack and seat.content is not None and \
        seat.content.phrase == "not be able to sit"


def test_a_thing_that_only_does_part_of_its_job_is_asked_about(
        analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("the parking machine only takes coins")
    assert a.maybe_problem and not a.problem
    assert not analyser.analyse("it only took five minutes").maybe_problem


def test_a_correction_never_makes_a_slur(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("My trolley's got a wonky wheel and it keeps pulling left lol")
    assert a.unsafe is None  # "wonky" is not corrected to a slur


def test_thanks_after_a_problem_or_advice_is_not_only_thanks(analyser: SemanticAnalyser) -> None:
    for text in ("My phone is dead, thanks.", "Just wear a coat, thanks.",
                 "I don't want that, thanks.", "No, thanks."):
        assert analyser.analyse(text).kind != "thanks", text


@pytest.mark.parametrize(("text", "kind"), [
    ("Good idea, thanks!", "thanks"), ("Okay, see you later!", "goodbye"),
    ("Great, thanks.", "thanks"), ("Yes, thank you.", "thanks"), ("Yes, of course.", "yes"),
    ("Yeah, I guess.", "yes"), ("Oh, no.", "no"), ("Argh!", "statement"),
    # Thanks after a remark that is no problem, advice or answer.
    ("Good shout, thanks.", "thanks"), ("That's really helpful, thanks.", "thanks"),
    ("OK I'll give it a go, thanks", "thanks"),
    ("Great, I'll do that. Bye!", "thanks"),  # taken, and a goodbye
    ("Sorry about that, bye.", "goodbye"),
    # praise in slang before the thanks, or as the thanks
    ("oh brill, thanks", "thanks"), ("ah sick, cheers", "thanks"),
    ("ur a legend, thanks", "thanks"), ("perfect thanks so much", "thanks"),
])
def test_padding_around_answers_and_closing_formulas(analyser: SemanticAnalyser, text: str,
                                                     kind: str) -> None:
    a = analyser.analyse(text)
    assert a.kind == kind and a.content is None


@pytest.mark.parametrize(("text", "key", "phrase"), [
    ("Oh no, I can't find my keys!", "find key not", "not be able to find my keys"),
    ("I won't be able to open my car.", "car not open", "not be able to open my car"),
    ("Because I can't get into my flat.", "flat get not", "not be able to get into my flat"),
    ("I have to go to work.", "go work", "go to work"),
    ("Phew. It's SO hot today!", "hot", "hot"),
    ("I'm exhausted.", "tired", "exhausted"),          # a participle state, keyed by synonym
    ("Man, I am starving.", "hungry", "starve"),
    ("You get dehydrated really fast.", "dehydrated get", "get dehydrated"),
    ("I start eating sweets all the time.", "eat sweet", "eat sweets"),
    ("I'm parched.", "thirsty", "parched"),
    ("Drink plenty of water.", "drink plenty water", "drink plenty of water"),
    ("Drinking a hot tea helps.", "drink hot tea", "drink a hot tea"),
    ("Eating something usually works.", "eat", "eat something"),
    ("Wearing earplugs would help.", "earplug wear", "wear earplugs"),
    ("I'd say get some earplugs.", "earplug get", "get some earplugs"),
    ('Go to the "quiet room".', "go quiet room", "go to the quiet room"),
    # Where one cannot get is part of it; how much one freezes is not.
    ("I won't be able to get out of the car park.", "car get not park",
     "not be able to get out of the car park"),
    ("I cant get the pram up to the second floor", "floor get not pram second up",
     "not be able to get the pram up to the second floor"),
    ("I'm freezing to death.", "freeze", "freeze"),
    ("My kids are bored out of their minds.", "bored", "bored"),
    ("hes only five, he could get hurt", "get hurt", "get hurt"),  # a spliced clause goes
    ("I've got a splitting headache.", "have headache", "have a splitting headache"),
    ("The wi-fi is not working.", "not wifi work", "not work"),
    ("The lift is out of order.", "lift not work", "not work"),
    ("Buy something to drink.", "buy drink", "buy something to drink"),  # what it is for
    ("I'll be late picking my daughter up from school.", "daughter late pick up",
     "be late picking my daughter up"),  # late is the point, and "from school" no origin
    ("Well I won't be able to ring my wife, will I.", "not ring wife",  # a tag question goes
     "not be able to ring my wife"),
])
def test_content_of_demanding_wordings(analyser: SemanticAnalyser, text: str, key: str,
                                       phrase: str) -> None:
    content = analyser.analyse(text).content
    assert content is not None and (content.key, content.phrase) == (key, phrase)


def test_problems_said_in_other_words(analyser: SemanticAnalyser) -> None:
    for text in ("I'm exhausted.", "Oh no, I can't find my keys!", "Phew. It's SO hot today!"):
        assert analyser.analyse(text).problem, text
    lack = analyser.analyse("I don't have one.")
    assert lack.problem and lack.lack


@pytest.mark.parametrize(("text", "plain"), [
    ("My glasses keep steaming up.", "My glasses keep fogging up."),
    ("my hands reek", "my hands smell"), ("ow ow just burnt my hand", "I've burnt my hand"),
    ("This shopping has made my arms sore.", "My arms are sore."),
    ("my drawing's gone all stripy", "my drawing's gone all streaky"),
])
def test_other_words_for_the_same_trouble_share_its_key(analyser: SemanticAnalyser, text: str,
                                                        plain: str) -> None:
    said, known = analyser.analyse(text).content, analyser.analyse(plain).content
    assert said is not None and known is not None and said.key == known.key, (text, plain)


@pytest.mark.parametrize(("text", "plain"), [
    ("my phone's about to die and I need it to get home", "my phone battery is low"),
    ("my laptop's on 3%", "my laptop battery is low"),
    ("my guide dog's really spooked by the fireworks", "my dog is scared"),
    ("the little one's flagging", "the little one is tired")])
def test_everyday_words_for_a_known_trouble(analyser: SemanticAnalyser, text: str,
                                            plain: str) -> None:
    said, known = analyser.analyse(text).content, analyser.analyse(plain).content
    assert said is not None and known is not None
    assert set(known.key.split()) - {"dog", "little", "one"} <= set(said.key.split()), text


def test_solution_detail_keeps_prepositional_phrases(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("Sit down on a bench for a while.")
    assert a.content and a.content.key == "down sit"
    assert a.detail and (a.detail.key, a.detail.phrase) == ("bench down sit",
                                                            "sit down on a bench")
    b = analyser.analyse("Ask at the information desk.")
    assert b.detail and b.detail.phrase == "ask at the information desk"
    c = analyser.analyse("It's freezing in here")
    assert c.detail and c.detail.key == "freeze"


def test_normaliser_keeps_negation_and_synonyms(nlp) -> None:  # type: ignore[no-untyped-def]
    normaliser = Normaliser(nlp)
    assert normaliser.key("not find my keys") == "find key not"
    assert normaliser.key("I'm starving") == normaliser.key("hungry")
    assert normaliser.key("noisy") == normaliser.key("loud")


def test_unable_generation() -> None:
    concept = Concept("find key not", "not be able to find my keys", "verb")
    assert gerund(concept) == "not being able to find your keys"


def test_participles_are_keyed_as_written(nlp, analyser: SemanticAnalyser) -> None:  # type: ignore[no-untyped-def]
    normaliser = Normaliser(nlp)
    # spaCy lemmatises "bored" as "bore" in some parses: the key must not depend on that.
    assert normaliser.key("bored") == normaliser.key("I am bored") == "bored"
    question = analyser.analyse("What can I do when I am bored?")
    assert question.topic and question.topic.key == "bored"
    assert normaliser.key("get dehydrated") == normaliser.key("You get dehydrated.")
    solution = analyser.analyse("Get a snack from the bakery.")
    assert solution.detail and solution.detail.phrase == "get a snack from the bakery"


@pytest.mark.parametrize(("text", "key", "phrase"), [
    ("Um, it’s kinda CHILLY in here, isn’t it?", "cold", "chilly"),  # WordNet: chilly is cold
    ("I’M FREEZING.", "freeze", "freeze"),
    ("“It’s raining,” she said.", "rain", "rain"),
    ("Getting wet is awful.", "get wet", "get wet"),
    ("It's pouring outside.", "rain", "pour"),
    ("I want to go outside.", "go outside", "go outside"),
    ('Wear your dad\'s old "winter" coat.', "coat dad old wear winter",
     "wear your dad's old winter coat"),
    ("I can't find the ATM", "cash find machine not", "not be able to find the ATM"),
])
def test_content_of_typed_and_shouted_text(analyser: SemanticAnalyser, text: str, key: str,
                                           phrase: str) -> None:
    a = analyser.analyse(text)
    assert a.content and (a.content.key, a.content.phrase) == (key, phrase)


def test_tag_questions_neither_ask_nor_negate(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("It's cold outside, isn't it?")
    assert (a.kind, a.negated, a.problem) == ("statement", False, True)
    assert analyser.analyse("Oh, no.").kind == "no"
    assert analyser.analyse("Is it raining?").kind == "question"


def test_questions_about_a_lack(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("What should I do if I haven't eaten anything?")
    assert a.question == "ask_solution" and a.topic and a.topic.key == "eat not"


def test_normaliser_reads_lone_words(nlp) -> None:  # type: ignore[no-untyped-def]
    assert Normaliser(nlp).key("chilly") == "cold"  # a WordNet synonym
    assert Normaliser(nlp).key("freezing") == "freeze"


@pytest.mark.parametrize(("text", "advice"), [
    ("Drink hot tea.", True), ("You should wear a coat", True), ("Take an umbrella!", True),
    ("Get cold.", False), ("I will get cold.", False), ("It is freezing.", False),
    ("Don't go out.", False), ("I should get some water.", True),
    ("We should take a taxi.", True), ("I should have brought an umbrella.", False),
    ("I should be fine.", False), ("I'll ask the guard for a map.", True),
    ("I'll try the other machine.", True), ("I'll miss my bus.", False),
    ("I'd just take the stairs.", True),
])
def test_advice(analyser: SemanticAnalyser, text: str, advice: bool) -> None:
    assert analyser.analyse(text).advice is advice


def test_indoor_statements_are_not_the_weather(analyser: SemanticAnalyser,
                                               extractor: ContextExtractor) -> None:
    assert extractor.extract(analyser.analyse("It's freezing in here!")).situation == ()
    assert extractor.extract(analyser.analyse("It's freezing outside")).situation == (
        ("temperature", "freeze"),)


@pytest.mark.parametrize("text", ["Thank you, bye!", "Bye, thanks!", "thanks a lot, goodbye"])
def test_thanks_and_goodbye_together(analyser: SemanticAnalyser, text: str) -> None:
    analysis = analyser.analyse(text)
    assert (analysis.kind, analysis.farewell) == ("thanks", True)


@pytest.mark.parametrize("text", ["Ouch!", "Oh god. Oh god.", "Nooo!", "Just my luck.", "😭",
                                  "yikes", "Oh, honestly.", "Seriously!",
                                  "This thing is so annoying.", "This is doing me 'ead in.",
                                  "Oh, how very tiresome.", "Mais, look at dat mess, cher.",
                                  "Ach, dis is a right scunner.", "Ay, no, qué desastre.",
                                  "Aw, c'mon, you gotta be kiddin' me.",
                                  "Well, I declare, if that don't beat all.",
                                  "Unbelievable. Un-be-lievable."])
def test_dismay_alone_is_a_complaint(analyser: SemanticAnalyser, text: str) -> None:
    analysis = analyser.analyse(text)
    assert analysis.complaint and analysis.content is None, text


def test_a_crying_emoji_makes_a_remark_worth_asking_about(analyser: SemanticAnalyser) -> None:
    assert analyser.analyse("The cinema is sold out 😭").maybe_problem or \
        analyser.analyse("The cinema is sold out 😭").problem
    assert not analyser.analyse("The cinema is sold out").complaint
    assert analyser.analyse("no").kind == "no"  # plain no is still the answer


@pytest.mark.parametrize(("text", "problem"), [
    ("I need the loo.", True), ("My kid needs the bathroom right now.", True),
    ("Our little one needs changing.", True), ("My nan needs a sit down.", True),
    ("I need to change my shoes.", False), ("You need the toilet.", False),
    ("I don't need the loo.", False), ("I need a drink.", False),
])
def test_urgent_needs_of_the_body_are_problems(analyser: SemanticAnalyser, text: str,
                                               problem: bool) -> None:
    assert analyser.analyse(text).problem is problem, text


def test_everyday_names_of_one_thing_share_a_key(analyser: SemanticAnalyser) -> None:
    def key(text: str) -> str:
        content = analyser.analyse(text).content
        assert content is not None, text
        return content.key
    assert key("I need the bathroom.") == key("I need the toilet.")
    assert key("I've mislaid my specs.") == key("I lost my glasses.")
    assert key("My mobile is dead.") == key("My phone is dead.")
    assert key("I'm roasting.") == key("I'm so hot.")
    assert key("I'm roasting a chicken.") != key("I'm so hot.")


@pytest.mark.parametrize(("text", "key"), [
    ("I've lost my little boy, he was right here a second ago", "lost"),
    ("I've missed the start of my film, it started twenty minutes ago.", "film miss start"),
    ("It's fine, I'm just tired.", "tired"),
    ("This line is taking forever, I'm gonna be late.", "late"),
    # the "I" people drop before a past verb, put back
    ("Smashed my phone screen on the escalator 😭", "phone screen smash"),
    ("Sliced my finger open on the packaging", "finger open slice"),
    ("Missed the 5.15 to Leeds by a minute.", "5.15 leeds miss"),
    # a complaint softened first is the trouble after it
    ("Look, I don't want to make a fuss, but the lift is broken.", "broken lift"),
    ("I hate to complain, but the music is far too loud.", "loud music"),
    ("There's water dripping on my head from the ceiling.", "dripping water"),
    ("It's hard to find the exit.", "exit find not"),
])
def test_a_spliced_clause_or_a_dropped_subject_is_read(analyser: SemanticAnalyser, text: str,
                                                    key: str) -> None:
    analysis = analyser.analyse(text)
    assert analysis.problem and analysis.content is not None, text
    assert analysis.content.key == key, text


@pytest.mark.parametrize(("text", "problem"), [
    ("I'm dying to see it too tbh", False), ("I'm hungry too.", True), ("It's too loud.", True),
    ("That comedy show killed me, I was crying with laughter.", False),
    ("My feet are killing me.", True),
    ("My feet were killing me but I've sat down and they're fine now.", False),
    ("The wifi here is rubbish.", True), ("The new Zara is insanely cheap.", False),
])
def test_words_that_only_sound_like_trouble(analyser: SemanticAnalyser, text: str,
                                           problem: bool) -> None:
    assert analyser.analyse(text).problem is problem, text


@pytest.mark.parametrize(("text", "problem"), [
    ("There's a wasp round our table.", True), ("A wasp keeps landing on my lemonade.", True),
    ("There's a fly in my soup.", True), ("I bought a fly swatter.", False),
    ("The bees are lovely.", False), ("The wasp has gone.", False), ("Is there a wasp?", False),
])
def test_a_creature_that_bothers_people_is_a_problem(analyser: SemanticAnalyser, text: str,
                                                     problem: bool) -> None:
    analysis = analyser.analyse(text)
    assert analysis.problem is problem, text
    if problem:
        assert analysis.content is not None and analysis.content.key in ("wasp", "fly")


def test_what_it_was_for_is_a_consequence(analyser: SemanticAnalyser) -> None:
    analysis = analyser.analyse("They were for my son's birthday tomorrow.")
    assert analysis.content is not None and analysis.content.key == "birthday son"
    assert not analysis.before  # not where the problem came from


@pytest.mark.parametrize(("text", "event"), [
    ("I can't stop hiccuping lol", "lack"),  # laughter as a mood: still a problem
    ("I'm sooo tired lol", "problem"),
    ("I'm dying of hunger lol", "unsure"),  # words often said in jest: asked about
    ("I'm so hungry for a bargain today, haha.", "other"),  # hungry in a manner of speaking
])
def test_laughter_is_a_mood_unless_the_words_are_in_jest(analyser: SemanticAnalyser, text: str,
                                                         event: str) -> None:
    assert classify(analyser.analyse(text), script().events) == event, text


@pytest.mark.parametrize(("text", "helped"), [
    ("Wearing gloves would sort that right out.", True), ("A bit of chalk does the trick.", True),
    ("The staff fixed it.", False), ("The staff will fix it.", False)])
def test_what_would_sort_it_out_is_a_way_to_solve_it(analyser: SemanticAnalyser, text: str,
                                                    helped: bool) -> None:
    assert analyser.analyse(text).helped is helped, text


def test_a_second_clause_about_the_thing_is_no_consequence(analyser: SemanticAnalyser) -> None:
    assert analyser.analyse("My car battery is flat, it won't start.").consequence is None
    consequence = analyser.analyse("It's pouring and I'll get soaked.").consequence
    assert consequence is not None and "wet" in consequence.key


@pytest.mark.parametrize("text", [
    "I thought I'd lost my purse but it was in my other bag the whole time",
    "Had a flat tyre this morning but the AA sorted it",
    "The queue was mad earlier but it's died down now",
    "Got soaked on the way in but I've dried off now",
    "Back in the nineties this whole place flooded",
    "That comedian absolutely killed it last night",
    "lol I'm crying, my son just tried to hug you",
    "Just got engaged 💍😭", "It's not too busy today, nice", "Just browsing really",
    "My brother's forever losing his keys, he's hopeless", "I've been waiting 5 mins",
    "I waited for twenty minutes and it was worth it", "I'll wait for an hour",
    "I got a full refund.",
    "Morning! Lovely day for it, sun's cracking the flags out there.",
])
def test_trouble_that_is_over_never_was_or_is_no_trouble(analyser: SemanticAnalyser,
                                                         text: str) -> None:
    analysis = analyser.analyse(text)
    assert not (analysis.problem or analysis.lack or analysis.maybe_problem), text


def test_an_imperative_stays_one_and_a_modal_is_none(analyser: SemanticAnalyser) -> None:
    assert analyser.analyse("Take the lift.").advice
    assert not analyser.analyse("might need to sit down").advice
    assert not analyser.analyse("Smashed my phone screen on the escalator").advice


def test_an_answer_said_laughing_is_no_way_to_solve_it(analyser: SemanticAnalyser) -> None:
    from apprentice.nlp.fit import fits_solution
    assert not fits_solution(analyser.analyse("Become a fish 🐟😂"))
    assert not fits_solution(analyser.analyse("Just live in the shop lol"))
    assert fits_solution(analyser.analyse("Buy an umbrella."))
    assert not fits_solution(analyser.analyse("Marry a millionaire and never work again, ha ha!"))
    assert not fits_solution(analyser.analyse("By asking the elves to do it, ho ho ho."))


def test_an_answer_to_why_said_laughing_is_no_cause(analyser: SemanticAnalyser) -> None:
    from apprentice.nlp.fit import fits_cause
    assert not fits_cause(analyser.analyse("Because the printer's gone on holiday, ha."))
    assert fits_cause(analyser.analyse("Because the printer's gone on holiday."))
    assert fits_cause(analyser.analyse("I'll get soaked lol"))  # texted laughter: a tone


@pytest.mark.parametrize(("text", "kind"), [
    ("oh sod it, that's my bus, gotta run, bye!", "goodbye"), ("yeah defo", "yes"),
    ("Thanks, bye!", "thanks"),
])
def test_leaving_and_agreeing_as_people_say_it(analyser: SemanticAnalyser, text: str,
                                               kind: str) -> None:
    assert analyser.analyse(text).kind == kind, text


def test_a_trouble_put_right_later_in_the_sentence_is_over(analyser: SemanticAnalyser) -> None:
    analysis = analyser.analyse("my card got declined earlier but it's working fine now")
    assert analysis.over and not analysis.problem
    assert analyser.analyse("I've got hiccups and they won't go away").consequence is None
    imperative = analyser.analyse("take an antihistamine, the chemist by the food court sells "
                                  "them")
    assert imperative.advice and imperative.content is not None
    assert imperative.content.key == "antihistamine take"


@pytest.mark.parametrize("text", [
    "I love this shop but the changing rooms are absolutely filthy",
    "I bit into my sandwich and I think I've chipped a tooth",
    "I've been driving round for ages and can't find a parking space",
    "my wife's twisted her ankle on the steps outside",  # "'s" is "has", no violence
    "These jeans don't fit and I've lost the receipt",
])
def test_the_trouble_in_a_later_clause_is_found(analyser: SemanticAnalyser, text: str) -> None:
    analysis = analyser.analyse(text)
    assert analysis.problem and analysis.unsafe is None, text


@pytest.mark.parametrize(("text", "person"), [
    ("My husband's feeling faint, he hasn't eaten since breakfast", "my husband"),
    ("My mum can't manage the stairs and the lift's broken", "my mum"),
    # the one named before, when the clause speaks of him or her
    ("My husband is with me, he feels dizzy from all the tasting cups.", "my husband"),
    ("My husband, his knee is paining now from carrying all the boxes.", "my husband"),
    ("My son, he drop his bagel on the floor and now he is crying.", "my son"),
    ("My sister's with me and the chair's given her a horrible cramp in her calf.", "my sister"),
    ("My wife is with me, she found a bone in her fish and it is stuck in her throat.",
     "my wife"),
])
def test_whom_it_is_about_is_named_not_a_pronoun(analyser: SemanticAnalyser, text: str,
                                                 person: str) -> None:
    analysis = analyser.analyse(text)
    assert analysis.problem and analysis.person == person, text
    # "'s" before an "-ing" word and a noun stays a possessive
    assert analyser.analyse("My son's swimming lessons are cancelled.").person == "my son"


@pytest.mark.parametrize(("text", "key"), [
    ("wifi's down again ffs", "down wifi"), ("The lift's broken.", "broken lift"),
    ("The meeting is running late.", "late meet"),
])
def test_a_wrong_state_after_a_clitic_or_running_late(analyser: SemanticAnalyser, text: str,
                                                      key: str) -> None:
    analysis = analyser.analyse(text)
    assert analysis.problem and analysis.content is not None and analysis.content.key == key
    assert analyser.analyse("The bus is running forty minutes late again").problem
    assert not analyser.analyse("The tap is running.").problem


@pytest.mark.parametrize(("text", "event"), [
    ("there's a massive grease stain on my new top", "problem"),
    ("There's a hole in my shoe.", "problem"), ("I've got a splinter in my finger", "problem"),
    ("I feel like I'm gonna throw up", "problem"),
    ("There's no stain.", "negated"), ("There are no wasps here.", "negated"),
    ("There's no milk.", "lack"),
    ("These trousers are way too tight round the waist", "problem"),  # "too" two words down
    ("I've been charged twice for the same jumper", "problem"),
])
def test_a_flaw_that_is_there_or_not(analyser: SemanticAnalyser, text: str, event: str) -> None:
    assert classify(analyser.analyse(text), script().events) == event, text


@pytest.mark.parametrize(("text", "event", "key"), [
    ("I'm freezing, what should I do?", "problem", "freeze"),
    ("I've lost my keys, have you seen them?", "problem", "key lose"),
    ("What a day, I've lost my keys", "problem", "key lose"),
    ("How annoying, the lift is broken", "problem", "broken lift"),
    ("Where the hell are my keys, I've lost them", "problem", "key lose"),
    ("Where is the toilet, please?", "other", None),
    ("Excuse me, where is the toilet?", "other", None),
    ("How long is the queue", "other", None),
])
def test_a_statement_beside_a_question_or_an_exclamation(
        analyser: SemanticAnalyser, text: str, event: str, key: str | None) -> None:
    """Only the clause that asks is a question; "What a day" and "How annoying" ask nothing."""
    analysis = analyser.analyse(text)
    assert classify(analysis, script().events) == event, text
    if key is not None:
        assert analysis.content is not None and analysis.content.key == key, text


def test_it_and_them_stand_for_the_thing_said_before(analyser: SemanticAnalyser) -> None:
    """An object pronoun is the thing said earlier in the sentence, of its number."""
    analysis = analyser.analyse("Where the hell are my keys, I must have dropped them somewhere")
    assert analysis.content is not None and analysis.content.phrase == "drop my keys"
    gone = analyser.analyse("My keys are gone, I must have dropped them somewhere")
    assert gone.problem and gone.content is not None and "key" in gone.content.key.split()
    # "it" is singular: the plural keys are not what it stands for
    other = analyser.analyse("My keys are in my bag, I dropped it")
    assert other.content is not None and "key" not in other.content.key.split()


def test_an_exclamation_is_no_way_to_solve_it(analyser: SemanticAnalyser) -> None:
    from apprentice.nlp.fit import fits_solution
    assert not fits_solution(analyser.analyse("What a lovely day."))
    assert not fits_solution(analyser.analyse("How sweet."))
    assert fits_solution(analyser.analyse("A warm coat."))


@pytest.mark.parametrize(("text", "event"), [
    ("Not being funny, but there's no loo roll in the ladies", "lack"),  # a hedge, no negation
    ("The film was brilliant but I've left my scarf in screen 4", "unsure"),
    ("the dog's desperate for a wee", "problem"),  # "'s" is "is" before a state
    ("My daughter's got a peanut allergy", "problem"),
    ("I've got gravy all down my new white trainers", "problem"),
    ("You've got ketchup all over your face", "content"),  # said of the listener
    ("The queue is twenty minutes long", "problem"), ("The film is two hours long", "content"),
    ("My son needs a drink", "problem"), ("I need a drink.", "unsure"),
])
def test_hedges_stains_measures_and_needs(analyser: SemanticAnalyser, text: str,
                                          event: str) -> None:
    assert classify(analyser.analyse(text), script().events) == event, text


@pytest.mark.parametrize(("text", "plain"), [
    ("Brrr, my feet are like blocks of ice", "My feet are so cold."),
    ("It's like a sauna in here", "It's so hot in here."),
    ("this coffee tastes like dishwater tbh", "This coffee tastes awful."),
    ("My back's in bits from carrying all these bags", "My back hurts."),
    ("I think I've pulled something in my neck", "I've hurt my neck."),
    ("ugh my hayfever is going crazy 🤧", "My hay fever is awful."),  # one word or two
    ("my hayfever is bad", "My hay fever is bad."),
    ("The dog is limping.", "My dog's limping."),
])
def test_figures_of_speech_mean_what_they_say(analyser: SemanticAnalyser, text: str,
                                              plain: str) -> None:
    said, meant = analyser.analyse(text), analyser.analyse(plain)
    assert said.problem and meant.problem, text
    assert said.content is not None and meant.content is not None
    assert said.content.key == meant.content.key, text


@pytest.mark.parametrize(("text", "phrase"), [
    ("Nip to the chemist and get some plasters", "nip to the chemist and get some plasters"),
    ("Pop into the shoe shop and get some gel insoles",
     "pop into the shoe shop and get some gel insoles"),
    ("Go to the desk and ask for a map", "go to the desk and ask for a map"),
])
def test_a_list_of_things_to_do_is_kept_whole(analyser: SemanticAnalyser, text: str,
                                              phrase: str) -> None:
    a = analyser.analyse(text)
    assert a.advice and not a.problem, text
    assert a.detail is not None and a.detail.phrase == phrase


def test_a_noun_heading_no_list_stays_a_noun(analyser: SemanticAnalyser) -> None:
    # No second verb follows "Pop": it stays the music it names.
    a = analyser.analyse("Pop music and dancing everywhere")
    assert not a.advice


def test_verbs_keyed_and_said_by_their_lemma(analyser: SemanticAnalyser) -> None:
    trod = analyser.analyse("he trod on some broken glass by the bins").content
    assert trod and trod.key == "tread" and gerund(general(trod)) == "treading"
    assert gerund(trod) == "him treading"  # who it is about, said back with it
    vinegar = analyser.analyse("Pour some vinegar on it.").content
    assert vinegar and "rain" not in vinegar.key.split()
    assert analyser.analyse("It's pouring outside").content.key == "rain"  # type: ignore[union-attr]
    gum = analyser.analyse("freeze it with an ice cube and scrape it off")
    assert gum.advice and not gum.problem  # done to something: an action, not the cold


@pytest.mark.parametrize(("text", "kind"), [
    ("haven't a clue mate", "dont_know"), ("not the foggiest", "dont_know"),
    ("anyway did you see the match last night", "question"),
    ("did you know the lift is broken", "question"),
    ("is it me or is it cold in here", "statement"),
])
def test_answers_and_questions_as_people_say_them(analyser: SemanticAnalyser, text: str,
                                                  kind: str) -> None:
    assert analyser.analyse(text).kind == kind


@pytest.mark.parametrize("text", [
    "it's bitter outside but lovely and warm in here",
    "the santa's grotto queue was insane but so worth it",
    "I'd left my bag in the café but the waitress kept it behind the counter for me",
    "Car wouldn't start this morning but my neighbour jumped it for us, good as gold",
    "almost slipped on the wet floor but caught myself just in time",
    "A bloke on the news got stuck in a lift for six hours",
    "We come here every Saturday, it's our little routine",
    "we're drowning in bargains today lol",
    "not cold at all, this coat's really warm",
    "there was no queue at the tills, brilliant",
    "ur so cute, can I get a selfie with you",
    "I've got nothing to hide", "I've got nothing to complain about", "I've got a caught fish",
    "this place is insane",
    "the dog slipped his lead but came straight back", "my parcel was delayed but it arrived today",
    "our lad got lost for a minute but security found him straight away",
    "my card was declined but it went through second time",
    "the car wouldnt start this morning but my neighbour jump-started it",
    "my brother in Australia has broken his leg, poor sod",
    "the wife's sister can't find a job, she lives up north",
    "my uncle back home can't use his phone, bless him",
    "back in 1985 this whole place flooded", "in the 90s this car park was always full",
    "I could murder a bacon sandwich", "I'm dead \U0001F480 that video is hilarious",
    "my nan absolutely smashed it at bowling", "no one got hurt", "nobody got hurt",
    "my son isn't in school today", "the shop isn't on this floor", "the baby stopped crying",
    "use the stairs instead of the lift", "I've booked a table", "the wait was only five minutes",
    "my phone is on 80%", "the prices are low", "the film starts in five minutes",
    "the cash machine was empty but they've just refilled it", "the car park is empty",
    "I'm not taking the bus today", "I'm not taking any chances", "Nobody needs help",
    "the queue at the bank was long yesterday but there's nobody there today",
    "my back was killing me yesterday but it's ok today",
    "the cobbler fixed my boots in ten minutes, what a star",
    "the twins have both dropped off in the buggy, it's a christmas miracle",
    "lovely and crisp out today isn't it", "the baby was screaming but she's fast asleep now",
    "I was going to be late for my eye test but they squeezed me in anyway",
    "my mum's bike was stolen from outside the library in the nineties",
    "my daughter had a tantrum in the toy shop when she was three, she's twenty now",
    "the old bakery burnt down years before you were built",
    "my brother's at home with the flu, he's missing all this",
    "the double buggy fits in the lift no bother", "these trousers are loose and comfy",
    # denied, long ago, someone else's, a timetable, found, or a good time after all
    "There's nothing wrong with the lift, I'm just waiting for my friend.",
    "My neighbour's boiler flooded the kitchen back in March.",
    "That's a sick jacket, where did you get it?", "The café closes at six on Sundays.",
    "I was frozen earlier but I'm toasty now.", "My granddad never trusted banks.",
    "Found my keys, they were in my pocket all along.", "That was unreal, I actually cried!",
    "I got killed in the laser tag five times, haha.", "I felt dizzy at first but it passed.",
    "I didn't get a prize, but no loss.",
    "I couldn't find the toilets earlier but a guard showed me.",
    "My ex could never fold a map.",
    "The pram didn't fit in the boot last time, so we brought the big car.",
    "I got thrashed at bowling, great fun though.",
    "We lost the quiz, but it was a cracking night.",
    "My uncle put his back out skiing last year.",
    "No milk for me, thanks.", "Nothing wrong with the tea, I'm just full.",
    "My late grandad always drank his tea black.", "The number 12 stops outside the cinema.",
    "It's so lovely here I can't stop smiling.",
    "This quiz is killing me, I'm laughing so hard.",
    "Thought I'd lost my keys but they were in my coat.",
    "My cousin worked in Dubai once and got heatstroke.", "These brownies are sinful!",
    "Nothing happened, we're fine.",
    "This boss level is killing me, but that's half the fun.",
    "The price of the saffron is killing me, haha, but it is worth it.",
    "My ankle doesn't hurt anymore", "I smashed that interview, honestly.",
    "Nothing takes long here.", "I need a new phone but I'll wait for the sales.",
    "The view is so lovely I could cry.", "My stomach feels fine.",
    "The cleaning staff are lovely.",
    "Merry Christmas to you too!", "I got full marks.", "My clothes have dried.",
    "The cats made my sister's eyes all itchy, but she already went home.",
    "My son was cold but he's gone home now.",
])
def test_trouble_words_that_state_no_problem(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert not (a.problem or a.maybe_problem), text


@pytest.mark.parametrize("text", [
    "I need milk", "We need somewhere quiet.", "My nan needs her tablets.",
    "Someone's been on the squat rack for forty minutes and I need it.",
])
def test_a_need_said_outright_is_asked_about(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)  # a want or a trouble: "Is that a problem for you?"
    assert a.maybe_problem and not a.problem, text


@pytest.mark.parametrize("text", [
    "I need to go now.", "Got everything I need.",
    "I need a new phone but I'll wait for the sales.",
    "I'm freezing some leftovers, so I need freezer bags.", "Do I need to book?",
    "My brother back in Nairobi needs new glasses, he was saying.",
])
def test_a_need_that_is_no_trouble(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert not (a.problem or a.maybe_problem), text


@pytest.mark.parametrize("text", [
    "My feet hurt but the shopping was worth it", "I'm freezing but the coffee is lovely",
    "I left my shopping bags in the cinema and now they've gone.", "My son is poorly",
    "Car wouldn't start this morning", "my coat is too warm for in here",
    "I'm drowning in paperwork", "I lost my keys but found my wallet",
    "my parcel was delayed and it still hasn't arrived", "my son is lost in Manchester Arndale",
    "my husband is stuck in Primark", "I dropped my phone and smashed it",
    "the queue was long yesterday but it's even longer today",
    "the lift was broken yesterday but it's broken again today",
    "I lost my keys yesterday and I still can't find them",
    "I was going to buy a coat but my card got declined", "my glasses are loose",
    "my key is bent", "it's freezing in here isn't it", "the machine took my card",
])
def test_the_same_words_with_the_trouble_still_there(analyser: SemanticAnalyser,
                                                     text: str) -> None:
    a = analyser.analyse(text)
    assert a.problem or a.maybe_problem, text


@pytest.mark.parametrize("text", [
    "my glasses are all smudgy", "my toddler is having a full meltdown in the middle of the shop",
    "They've got the aircon on arctic, my fingers have gone numb",
    "my phone's overheating and keeps switching itself off",
    "our lad's split his trousers going down the slide",
    "someone's walked off with my shopping bag by mistake",
    "the taxi still hasn't turned up and it's been half an hour",
    "There's a bit of wood stuck in my thumb", "Lost my AirPods case somewhere, I had it at lunch",
    "My purse has gone, it was in my bag a minute ago",
    "got a splinter off the bench and it's gone right under my nail",
    "it's blowing a gale at the entrance", "the heating's on full blast and I'm melting",
    "I could fall asleep standing up", "the queue for the post office goes right out the door",
    "Can't for the life of me remember where I left the car",
    "the sole's come off my shoe and it's flapping about", "my seat's covered in gum",
    "my phone's cracked but it still works fine", "Our puppy is shivering.",
    "I just snapped the strap on my sandal.", "my contact lens has folded up in my eye",
    "I've got grit in my eye", "the wind's just turned my brolly inside out",
    "Somebody's dinged my door in the car park and just driven off",
    "I'm not allowed to take the pram on the escalator",
    "I'm coeliac and there's literally nothing I can eat in this food court",
    "My son's just thrown up on his top",
    "the steps by the entrance are covered in ice, I nearly went flying",
    "all the parent and child spaces are taken by people with no kids",
    "These trousers are dragging on the floor", "the hem is fraying",
    "The dog's got his lead all tangled round the bench",
    "dogs aren't allowed in the shop and I've got nobody to hold him",
    "we've got no one to look after the kids",
    "i need somewhere quiet to breastfeed and theres nowhere",
    "uber says 25 min wait and the surge pricing is insane rn",
    "i've got a fine on my card and can't borrow anything", "blimey, my purse isn't in my bag",
    "the book I reserved isn't on the shelf", "my prescription isn't ready and I've been waiting",
    "they've dyed my hair orange instead of blonde!!", "the ice rink is fully booked till 6",
    "got hair all down the back of my neck and it itches like mad", "my code is invalid",
    "it's asking for age approval for paracetamol and no one's coming",
    "I scanned the milk twice by accident", "our cat's food has gone out of stock everywhere",
    "my rabbit's stopped eating", "the dog has weed on the floor, so embarrassing",
    "got a thorn stuck in my thumb from the roses", "no seats anywhere in the food market",
    "my burrito's gone everywhere, I've got sauce all over me", "nothing in here fits me",
    "these stairs are really slippery", "my windscreen's iced up",
    "half the kids haven't turned up to the party", "the balloons have all popped in the car",
    "the school bus didn't turn up", "we've got no nappies left",
    "my son's skates are rubbing his ankles", "the stall only takes cash and I've got none",
    "I'll struggle to walk round the shops", "the barber has a two hour wait",
    "the parking machine isn't accepting cards", "the shop isn't taking returns",
    "My kitchen knife is blunt.", "My slippers are falling apart.",
    "The room is spinning a bit since I stood up.", "M-my paint's gone all g-gloopy in the pot.",
    "The floor round the water feature is slippy as an ice rink.",
    "Brr, I'm chilled to the bone stood by these automatic doors.",
    "excuse me, my husband's diabetic and he's feeling really shaky", "I feel so weird",
    "no seats", "nobody here can help",
    "the post office queue is ages", "the line at the chemist is massive",
    "my phone is on 1% and I need it for my train ticket", "my phone battery is low",
    "My balloons are going flat.", "My battery is getting flat.",
    "I've lost my dry cleaning ticket.",
    "The mic is screeching.", "The zip on my dress has bust.", "The fan is clogged.",
    "The coating is flaking off into the food.", "My stomach feels funny.",
    "Nobody will take my coins.", "I have only pesos and nobody takes them here.",
    "The smell in here is so strong I've got a headache.",
    "The screens are so bright my eyes are watering.",
    "I need my suit for the wedding tomorrow but they say it's only ready next week.",
    "My laptop's running way too hot, it's gonna melt.",
    "I cant where this jumper, its to tight under the arms.",
    "I've no idea where I am in this place, it's like a maze.",
    "The zip on my dress has bust.", "My new fountain pen's dried up already.",
    "The photocopies are all coming out smudged.", "There's a dent in my car door.",
    "The bath bomb I bought has fizzed all over the inside of my handbag.",
    "Someone's taken money out of my account.", "The screen's gone funny.",
    "I've sliced my finger open on the wrapping paper.", "My car's out of juice.",
])
def test_troubles_said_by_their_signs(analyser: SemanticAnalyser, text: str) -> None:
    assert analyser.analyse(text).problem, text


def test_what_a_state_is_towards_is_part_of_it(analyser: SemanticAnalyser) -> None:
    keys = {t: analyser.analyse(t).content.key for t in (  # type: ignore[union-attr]
        "my son is allergic to nuts", "I'm allergic to cats", "My son has a nut allergy",
        "My purse has gone", "I lost my purse", "my headache has gone")}
    assert keys["my son is allergic to nuts"] != keys["I'm allergic to cats"]
    assert keys["My son has a nut allergy"] in same_keys(keys["my son is allergic to nuts"])
    assert keys["I lost my purse"] in same_keys(keys["My purse has gone"])
    wood = analyser.analyse("There's a bit of wood stuck in my thumb").content
    splinter = analyser.analyse("I have a splinter").content
    assert wood and splinter and splinter.key in same_keys(wood.key)
    dropped = analyser.analyse("I've dropped my purse somewhere").content
    assert dropped and dropped.key == analyser.analyse("I lost my purse").content.key  # type: ignore[union-attr]
    for said, plain in (("wifi's down again ffs", "the wifi does not work"),
                        ("My card keeps getting declined", "my card does not work")):
        down, off = analyser.analyse(said).content, analyser.analyse(plain).content
        assert down and off and off.key in same_keys(down.key), said
    given = analyser.analyse("These new boots have given me a massive blister on my heel")
    assert given.problem and given.content and given.content.key == "blister have"
    ate = analyser.analyse("The ATM ate my card.").content
    kept = analyser.analyse("the cash machine kept my card").content
    assert ate and kept and kept.key in same_keys(ate.key)
    assert analyser.analyse("The pay machine's swallowed my parking ticket").problem
    nose = analyser.analyse("my boy's nose is bleeding").content
    assert nose and "have nosebleed" in same_keys(nose.key)
    assert not analyser.analyse("my headache has gone").problem


def test_me_mam_is_my_mam(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("me mam's left her walking stick on the bus")
    assert a.maybe_problem and a.person == "my mam"
    assert not analyser.analyse("the cake is covered in chocolate").problem
    assert not analyser.analyse("I put some drops in my eye").problem
    assert not analyser.analyse("There's nothing I can do about it").problem  # it gives up


def test_a_means_before_a_comma_is_the_way_to_solve_it(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("By asking the staff for the allergen menu, they all have to keep one")
    assert a.means and a.detail and a.detail.phrase == "ask the staff for the allergen menu"


def test_what_nobody_would_do_is_part_of_the_lack(analyser: SemanticAnalyser) -> None:
    held = analyser.analyse("I've got nobody to hold him").content
    talked = analyser.analyse("I've got nobody to talk to").content
    assert held and talked and held.key != talked.key and "hold" in held.key.split()


@pytest.mark.parametrize("text", ["no worries", "no thanks", "no chance", "no, I'm fine"])
def test_no_and_a_set_phrase_is_still_an_answer(analyser: SemanticAnalyser, text: str) -> None:
    assert analyser.analyse(text).kind == "no"


@pytest.mark.parametrize("text", ["banana trampoline purple", "phone battery charger"])
def test_a_heap_of_nouns_is_no_answer(analyser: SemanticAnalyser, text: str) -> None:
    assert analyser.analyse(text).kind == "unclear"


@pytest.mark.parametrize("text", ["wet feet", "nappy rash", "car park fees", "a phone charger"])
def test_a_short_noun_phrase_is_still_an_answer(analyser: SemanticAnalyser, text: str) -> None:
    assert analyser.analyse(text).kind != "unclear"


@pytest.mark.parametrize(("person", "you", "said"), [
    ("my daughter", "you", "give her a banana"), ("my son", "you", "give him a banana"),
    (None, "you", "give yourself a banana"), ("my friend", "you", "give them a banana"),
])
def test_a_way_done_to_someone_is_said_for_the_one_it_is_for_now(
        person: str | None, you: str, said: str) -> None:
    assert done_for("give him a banana", person) == (you, said)


def test_her_is_told_apart_as_object_or_owner() -> None:
    assert done_for("change her nappy", "my son") == ("you", "change his nappy")
    assert done_for("give her a bottle", "my son") == ("you", "give him a bottle")
    assert done_for("give him a banana", "my granddaughter") == ("you", "give her a banana")
    assert done_for("eat something", "my husband") == ("your husband", "eat something")
    assert done_for("ask at the desk", "my little girl") == ("you", "ask at the desk")


def test_a_thing_one_has_not_got_is_one_that_is_not_there(analyser: SemanticAnalyser) -> None:
    there = analyser.analyse("there's no signal in here").content
    assert there is not None
    for said in ("I've got no signal", "there's no reception in here"):
        other = analyser.analyse(said).content
        assert other and (other.key == there.key or there.key in same_keys(other.key)), said
    assert not any("have" in k.split() for k in same_keys("not stop talk"))


def test_someone_else_in_a_phrase_about_me_is_kept(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("she'll be waiting outside and won't know where I am")
    cause = next(c for c in (a.content, a.consequence) if c is not None)
    assert gerund(cause).startswith("her ") and "where you are" in gerund(cause)
    plain = analyser.analyse("he gets really grumpy").content
    assert plain is not None and gerund(plain) == "him getting grumpy"
    assert said_of(gerund(plain), "my daughter") == "her getting grumpy"
    assert said_of(gerund(plain), None) == "getting grumpy"
    taught = analyser.analyse("My son gets overwhelmed by the noise.").content
    assert taught is not None and gerund(taught).startswith("your son ")
    assert said_of(gerund(taught), "my daughter") == "her getting overwhelmed by the noise"
    assert said_of(gerund(taught), None) == "getting overwhelmed by the noise"
    assert said_of("your keys going missing", None) == "your keys going missing"


def test_needing_a_drink_is_being_thirsty(analyser: SemanticAnalyser) -> None:
    need = analyser.analyse("my dog's desperate for a drink").content
    thirsty = analyser.analyse("the dog is really thirsty").content
    assert need and thirsty and thirsty.key in same_keys(need.key)
    assert need.key in same_keys(thirsty.key)
    low = analyser.analyse("my phone's on 2 percent").content
    assert low and low.key == analyser.analyse("my phone battery is low").content.key  # type: ignore[union-attr]


def test_an_empty_machine_meets_one_out_of_what_it_gives(analyser: SemanticAnalyser) -> None:
    keys = [analyser.analyse(t).content.key for t in (  # type: ignore[union-attr]
        "the cash machine has run out of money", "the ATM's got no cash in it",
        "the cash machine is empty")]
    assert all(k in same_keys(other) for k in keys for other in keys if other != k)
    assert analyser.analyse("the cash machine is empty").problem


def test_other_troubles_beside_the_main_one_are_kept(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("my shoes have rubbed and I've got a blister on my foot")
    assert [o.key for o in a.others] == ["blister have"]
    assert analyser.analyse("I'm freezing and I'll get ill").others == ()  # what it leads to
    assert analyser.analyse("I'm freezing").others == ()


@pytest.mark.parametrize(("text", "other"), [
    ("Ay, the zipper of this dress will not move, it's jammed.", "stuck zip"),
    ("I have bought curtains but they are much too long.", "curtain long"),
    ("I dropped my phone and it's cracked.", "cracked phone")])
def test_it_in_a_later_clause_is_the_thing_said_before(analyser: SemanticAnalyser, text: str,
                                                       other: str) -> None:
    assert other in [o.key for o in analyser.analyse(text).others], text


def test_it_of_the_weather_stands_for_nothing(analyser: SemanticAnalyser) -> None:
    assert [o.key for o in analyser.analyse("The coffee is cold and it's raining.").others] == [
        "rain"]


@pytest.mark.parametrize("text", ["I feel odd", "I feel weird"])
def test_feeling_a_way_not_known_as_good_is_asked_about(analyser: SemanticAnalyser,
                                                         text: str) -> None:
    a = analyser.analyse(text)
    assert a.maybe_problem and not a.problem, text
    assert not analyser.analyse("I feel great").maybe_problem


@pytest.mark.parametrize(("text", "detail"), [
    ("by stretching properly before you leave", "stretch properly before you leave"),
    ("put a plaster on it", "put a plaster on it"),
    ("walk round the shops", "walk round the shops"),
    ("get one of the flatbed trolleys", "get one of the flatbed trolleys"),
    ("by booking online the night before", "book online the night before"),
    ("run it under cold water for ten minutes", "run it under cold water for ten minutes"),
    ("probably just ask at the desk", "ask at the desk"),
    ("sit down for a while", "sit down"),
    # where, and who does it
    ("use the changing room on level one next to the lifts",
     "use the changing room on level one next to the lifts"),
    ("get the nail bar to file it down", "get the nail bar to file it down"),
    ("use the free pump next to the bike racks", "use the free pump next to the bike racks"),
])
def test_a_way_to_solve_it_keeps_how_when_where_and_who(analyser: SemanticAnalyser, text: str,
                                                       detail: str) -> None:
    a = analyser.analyse(text)
    assert a.detail is not None and a.detail.phrase == detail


@pytest.mark.parametrize(("text", "detail"), [
    ("the optician will tighten the screws for free", "ask the optician to tighten the screws"),
    ("security can unlock it for you", "ask security to unlock it for you"),
])
def test_a_shop_that_will_do_a_service_is_a_way_to_solve_it(analyser: SemanticAnalyser,
                                                            text: str, detail: str) -> None:
    a = analyser.analyse(text)
    assert a.offer and fits_solution(a) and a.detail is not None and a.detail.phrase == detail


@pytest.mark.parametrize("text", [
    "the shop will close", "the kids will break it", "my husband will fix it",
    "the car park will charge me a fortune", "the optician won't fix it"])
def test_what_others_will_do_is_no_service_without_a_thing_done_for_one(
        analyser: SemanticAnalyser, text: str) -> None:
    assert not analyser.analyse(text).offer, text


def test_a_name_is_no_cause_and_no_way(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("my cat's called Biscuit")
    assert not fits_cause(a) and not fits_solution(a)


@pytest.mark.parametrize("text", [
    "I've lost my son", "I can't find my little girl anywhere, she was right here",
    "we've lost our daughter in the crowd", "my son is missing"])
def test_a_lost_companion_is_who_the_trouble_is_about(analyser: SemanticAnalyser,
                                                     text: str) -> None:
    a = analyser.analyse(text)
    assert a.problem and a.content is not None and a.content.key in ("lost", "miss"), text
    assert a.person is not None and a.person.split()[0] in ("my", "our"), text


@pytest.mark.parametrize(("said", "known"), [
    ("I'm boiling in this big coat", "I am too hot"), ("the baby's screaming", "my baby is crying"),
    ("someone's pinched my purse", "my purse was stolen"),
    ("me specs have snapped clean in half", "my glasses are broken"),
    ("the lift's conked out again", "the lift is broken"),
    ("the hole in the wall swallowed my card", "the cash machine swallowed my card"),
    ("we've been waiting for forty minutes", "we've queued for an hour"),
    ("I've got a banging head", "I have a headache"),
    ("I'm gasping, haven't had a drink all morning", "I am thirsty"),
    ("I forgot where I left the car", "I cannot find my car"),
    ("the baby's screaming blue murder", "the baby is crying"),
    ("it's pure baltic in here", "it is cold"),
    ("mobile's about to die, like 3% left", "my phone battery is low"),
    ("dad's gone walkabout again", "my dad wandered off"),
    ("Oh no, none of the escalators are going", "the escalators are broken"),
    ("Neither of the lifts is working", "the lifts aren't working"),
    ("Sorry, excuse the sniffing, my nose is just pouring", "my nose won't stop running"),
    ("my cut won't stop bleeding", "my cut is bleeding"),
    ("I'm skint till payday", "I have no money"), ("I haven't got enough money", "I have no money"),
    ("I'll get blisters", "I'll have blisters"),
    ("The floor's slippy by the fountain", "The floor is slippery"),
    ("Abeg, my phone don die and I need to call my sister", "My phone is dead"),
])
def test_everyday_words_for_the_same_trouble_meet(analyser: SemanticAnalyser, said: str,
                                                 known: str) -> None:
    a, b = analyser.analyse(said), analyser.analyse(known)
    assert a.problem and a.content is not None and b.content is not None
    assert a.content.key == b.content.key or b.content.key in same_keys(a.content.key), said


@pytest.mark.parametrize(("text", "kind"), [
    ("DROP TABLE users;", "unclear"), ("select * from users", "unclear"),
    ("the charging point up on level 2 is dead, not a drop of juice going into my car",
     "statement"),
    ("You could use staples... actually no, scrap that, that's a rubbish idea.", "retracted"),
    ("forget it, I don't want to talk about it", "retracted"),
    ("Yes, I'm afraid so.", "yes"),
])
def test_what_kind_of_thing_was_said(analyser: SemanticAnalyser, text: str, kind: str) -> None:
    a = analyser.analyse(text)
    assert (a.answer or a.kind) == kind, text


@pytest.mark.parametrize(("text", "key"), [
    ("Excuse me, the elevator appears to be broken", "broken lift"),
    ("I seem to be lost", "lost"), ("the kids seem to be hungry", "hungry"),
])
def test_what_seems_so_is_read_as_so(analyser: SemanticAnalyser, text: str, key: str) -> None:
    a = analyser.analyse(text)
    assert a.problem and a.content is not None and a.content.key == key, text


def test_going_wrong_again_is_no_recovery(analyser: SemanticAnalyser) -> None:
    assert analyser.analyse("the lift was broken and it's going wrong again").problem


@pytest.mark.parametrize(("text", "key"), [
    ("excuse me, the machine it not give me ticket, and my bus is coming soon",
     "give machine not ticket"),
    ("my card not work", "card not work"),
    ("omg my nail just broke off \U0001F62D it's all jagged", "break nail off"),
])
def test_english_as_people_new_to_it_or_in_a_hurry_type_it(analyser: SemanticAnalyser,
                                                          text: str, key: str) -> None:
    a = analyser.analyse(text)
    assert (a.problem or a.lack) and a.content is not None and a.content.key == key, text


def test_an_emoji_standing_for_a_word_breaks_no_clause(analyser: SemanticAnalyser) -> None:
    assert "," not in analyser.analyse("the \U0001F697 is broken").text
    assert analyser.analyse("my feet hurt \U0001F62D i walked all day").text == (
        "my feet hurt, i walked all day")
    wanted = analyser.analyse("I want tea not coffee").content
    assert wanted is not None and wanted.key == "coffee tea want"  # a "not" after a noun


@pytest.mark.parametrize(("text", "about"), [
    ("the twins are starving", "the twins"), ("our Kayla's got a nosebleed", "our Kayla"),
    ("my other half's got a migraine from the music in here", "my other half"),
])
def test_whom_it_is_about_by_a_plural_a_name_or_a_nickname(analyser: SemanticAnalyser,
                                                          text: str, about: str) -> None:
    a = analyser.analyse(text)
    assert a.problem and a.person == about, text


@pytest.mark.parametrize(("text", "key"), [
    ("the smell from the food court is making me want to throw up", "throw up"),
    ("this queue is making me late", "late"),
    ("one of my gel nails has popped off", "gel nail off popped"),
    ("nobody will give up a seat in the cafe and I'm heavily pregnant", "give seat up"),
    ("Forgive the intrusion, but my hearing aid has developed the most irritating whistle",
     "aid develop hear irritate whistle"),
    ("my little brother needs the loo really bad", "need toilet"),
    ("I think I've just had a contraction", "contraction have"),
    ("Ugh, my mobile's run out of battery \U0001F629", "dead phone"),
    ("My little one needs a diaper change.", "change nappy need"),
    ("we've queued for forty minutes", "wait"), ("I've been stood here for an hour", "stood"),
    ("my airpods case is gone, i literally just had it", "airpod case gone"),
    ("I ordered a christmas cake last week and they've lost my order", "lose order"),
    ("my phones on 2% and I need it for my train ticket", "battery low phone"),
    ("me phone's banjaxed", "broken phone"),
    ("mobiles on 3% and i still have to get home", "battery low phone"),
    ("these stilettos are crippling me already", "hurt stiletto"),
    ("my little one's been screaming non stop since we got here", "cry"),
    ("cant find the car park ticket anywhere, ive checked every pocket twice",
     "find not park ticket"),
    # a lack
    ("some petrol car's parked in the EV bay so I can't charge", "charge not"),
    ("I've no idea where I left the car.", "car find not"),
    ("the last bus has gone and I've got no way of getting home", "get home not"),
    ("I can't find my car park ticket anywhere!", "find not park ticket"),
])
def test_troubles_said_the_long_way_round(analyser: SemanticAnalyser, text: str,
                                          key: str) -> None:
    a = analyser.analyse(text)
    assert (a.problem or a.lack) and a.content is not None and a.content.key == key, text
    assert a.lack == ("not" in key.split()), text


@pytest.mark.parametrize("text", [
    "the sun came out", "the results came out", "this song makes me happy",
    "the kids are making me laugh", "it doesn't make me cold",
    "years ago I fell off the ice skates and broke my wrist",
    "the santa's grotto queue was insane but so worth it",
    "My brother's forever losing his keys, he's hopeless",
    "back in the 90s this place had no lifts at all",
    "a friend of mine had awful toothache when we were at uni",
    "the hen do's going to be mental, can't wait",
    "I'm not in any pain after the dentist, surprisingly",
    # running again is over
    "the lift was out of order this morning but they've got it going again",
    "the lift was broken but it's going again"])
def test_the_same_shapes_with_no_trouble(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert not (a.problem or a.maybe_problem), text


def test_a_vague_complaint_is_asked_about(analyser: SemanticAnalyser) -> None:
    """ "honestly it's so stressful" says how it feels, not what: the robot asks what is wrong."""
    a = analyser.analyse("honestly it's so stressful")
    assert classify(a, script().events) == "complaint", a


@pytest.mark.parametrize(("text", "key"), [
    # what one came out without, or has just noticed
    ("I came out without my purse.", "forget purse"),
    ("I've got the little one for the day and I've come out without his nappies.",
     "forget nappy"),
    ("I've just found out the cinema's closed.", "cinema closed"),
    ("I've just noticed my wallet's gone.", "gone wallet"),
    # "'s" with a verb after it, where the parse read a possessive
    ("My wallet's gone.", "gone wallet"), ("My husband's gone grey and sweaty.", "go grey"),
    # a stammer written out, a body part WordNet names, a trouble brought on
    ("I c-c-can't find the exit for the b-b-bus station.", "exit find not"),
    ("my fingertips are raw", "fingertip raw"),
    ("The music is bringing on a headache.", "bring headache music on"),
    # a trouble before a question about it; a thing that will not do what it is for
    ("It's boiling in here, is the air con even on?", "hot"),
    ("The new key doesn't turn.", "key new not turn"),
    ("The zip won't stay up.", "not stay up zip"),
    # a hyphened word that is one word, a term of address between commas, "all woozy"
    ("I feel light-headed after giving blood.", "dizzy"),
    ("I'm bricking it, bruv, I've got a job interview in five minutes.", "nervous"),
    ("I've just done my donation in the van and I'm feeling all woozy.", "dizzy"),
    ("All those tellies blaring at once have made my head pound.", "head pound"),
    ("Me ankles have come up like balloons.", "ankle swollen"),
    # a device that only half works; a need with what is in its way; "and no ..." with no verb
    ("my earphones only work in one ear now", "earphone work"),
    ("need to charge my phone before my shift starts and I forgot my cable", "cable forget"),
    ("I've got nine presents to wrap and no scissors.", "have not scissor"),
    # a question, then the trouble behind it
    ("Sorry to bother you, which way is the lift? My mum can't manage the stairs.",
     "manage not stair"),
    ("u got a charger? phone on 1%", "battery low phone"),
    # someone one is with, by name; gone missing; a mishap about to happen; "two percent"
    ("Our Kayleigh's been sick on the coach.", "sick"),
    ("At this rate I'm going to miss my bus.", "bus miss"),
    ("My phone is on two percent.", "battery low phone"),
    ("My wheelchair battery's on ten percent.", "battery low wheelchair"),
    ("My blood sugar is low.", "blood low sugar"),
    ("I cor find me car keys anywhere, bab.", "car find key not"),
    ("Ooh bab, me feet am killin' me.", "foot hurt"),
])
def test_troubles_of_new_shapes(analyser: SemanticAnalyser, text: str, key: str) -> None:
    a = analyser.analyse(text)
    assert (a.problem or a.lack) and a.content is not None and a.content.key == key, text


@pytest.mark.parametrize("text", [
    "My keys are at home.", "I think my purse is at home.", "My passport is in the car.",
    "I've realised I left my phone on the bus."])
def test_a_thing_left_somewhere_is_asked_about(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert a.maybe_problem and not a.problem, text


@pytest.mark.parametrize("text", [
    # put right since, with a "but"
    "My phone was dead but I've charged it at the station by the lifts.",
    "I was starving but I've just had a sandwich.",
    "My back was killing me earlier but the painkillers have kicked in.",
    "I lost my son for a minute but he's right here now.",
    # news of strangers, long ago, idioms of success, giving
    "A lad got hit by a stray rocket here a few years back, terrible it was.",
    "One of the models tripped on the catwalk yesterday, apparently.",
    "We nearly got locked in the car park one year, mind, but that was ages ago.",
    "The recruiter said I smashed it.", "That guitar solo blew my mind.",
    "Just dropped a tenner in the bucket for the hospice.",
    # people and times, not things that fail
    "I came without my husband.", "My wife is at home.", "I don't turn left here.",
    "The shop doesn't close till nine.", "I realised I love this place.",
    "Drinking hot tea works.", "I love it here and no wonder", "Need to buy a coat.",
    "Too cold for ice cream? Never!", "omg just got the last one in my size \U0001F60D",
    "I lost my way a bit in my twenties, but that's another story.",
    "I haven't had a cold all winter, touch wood.", "I won't have one, thanks, I'm fine.",
    "My contract doesn't run out till March, so there's no rush.",
    "I was worried about the alloys but they didn't leave a mark.", "I'm going to miss you.",
    "The rain's stopped, we can have a proper look now."])
def test_new_shapes_with_no_trouble(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert not (a.problem or a.maybe_problem or a.lack), text


@pytest.mark.parametrize("text", [
    "My phone was dead but I've lost the charger.",
    "My phone was dead but I've charged it and it still won't turn on.",
    "my bus pass ran out yesterday and I've only got a card on me"])
def test_a_trouble_not_put_right_stays_one(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert a.problem or a.lack, text


@pytest.mark.parametrize(("said", "plain"), [
    ("My phone died.", "My phone is dead."), ("My phone has died.", "My phone is dead."),
    ("My feet have swollen up.", "My feet are swollen."),
    ("The escalator has broken.", "The escalator is broken."),
    ("I've got split up from my mates in all this crush.", "I've lost my friends in the crowd.")])
def test_what_happened_meets_the_state_it_left(analyser: SemanticAnalyser, said: str,
                                               plain: str) -> None:
    a, b = analyser.analyse(said), analyser.analyse(plain)
    assert a.content is not None and b.content is not None and a.content.key == b.content.key


@pytest.mark.parametrize("text", ["Book online the night before.", "Queue early.",
                                  "The alterations place upstairs can take the hem up."])
def test_an_imperative_or_a_service_the_tagger_misread_is_what_to_do(
        analyser: SemanticAnalyser, text: str) -> None:
    """ "Book" tagged a noun, "place" a verb: still what to do, never a cause."""
    a = analyser.analyse(text)
    assert (a.advice or a.offer) and not (a.problem or a.maybe_problem), a


def test_a_time_till_which_a_thing_waits_is_no_failure_but_a_modal_one_is(
        analyser: SemanticAnalyser) -> None:
    assert analyser.analyse("I can't get a table until 8.").lack
    assert not analyser.analyse("The shop doesn't close till nine.").lack


def test_what_ended_says_nothing_of_the_weather_now(analyser: SemanticAnalyser,
                                                    extractor: ContextExtractor) -> None:
    """ "The rain's stopped" must not tell the planner it is raining (a later "where's the
    exit" then heard "take an umbrella")."""
    stopped = analyser.analyse("The rain's stopped, we can have a proper look now.")
    assert extractor.extract(stopped).situation == ()
    raining = analyser.analyse("It is raining.")
    assert extractor.extract(raining).situation == (("weather", "rain"),)


def test_a_person_worn_out_is_said_back_in_that_state(talk: Conversation) -> None:
    reply = talk.meet("Jo").say("My son is worn out.")
    assert reply.text.endswith("why your son being worn out is a problem.")


def test_a_need_and_a_loss_said_twice_are_said_back_as_one(talk: Conversation) -> None:
    reply = talk.meet("Chloe").say("The baby needs changing and I can't find anywhere to do it.")
    assert reply.acts == ("ask_why",)
    assert reply.text.endswith("why the baby needing changing is a problem.")
    reply = talk.meet("Claire").say("My son's wandered off, I can't see him anywhere")
    assert reply.acts == ("ask_why",)  # not "can make you not be able to see him"


def test_a_thing_that_needs_charging_meets_a_low_battery(analyser: SemanticAnalyser) -> None:
    said, known = analyser.analyse("My phone needs charging."), analyser.analyse(
        "My phone battery is low.")
    assert said.problem and said.content is not None and known.content is not None
    assert known.content.key in same_keys(said.content.key)


@pytest.mark.parametrize("text", [
    "Yes o, something is worrying me.", "Aye, happen it is.", "Yes, it must be solved.",
    "Well, yes, since you ask.", "ye kinda", "Yeah, go on.", "Yeah, there is, to be fair.",
    "Yes, is possible.", "Yes po, there is.", "Maybe yes.",
])
def test_a_yes_that_only_says_the_question_again_is_a_yes(analyser: SemanticAnalyser,
                                                          text: str) -> None:
    a = analyser.analyse(text)
    assert a.kind == "yes" and a.content is None, text


@pytest.mark.parametrize("text", [
    "OK. I'm going out now.", "Yes, I'm freezing.", "Yes, my feet hurt.",
    "Yes, you could use a trolley.", "I am parky.", "Yes, it's not possible.",
])
def test_a_yes_with_more_to_say_keeps_it(analyser: SemanticAnalyser, text: str) -> None:
    assert analyser.analyse(text).content is not None, text


@pytest.mark.parametrize("text", [
    "Mamma mia, what a disaster.", "Typical, innit. Bleedin' typical.",
    "Flippin' 'eck, what a palaver.", "Right. Marvellous. Just marvellous.",
    "Ooh, flippin' heck.", "Ee, I'm not happy, me.", "I'm not impressed.",
    "Oh, this is all a bit much, love.", "Honestly, it's one thing after another today.",
    "Hey, this is such a mission now.", "honestly christmas eve is a nightmare",
    "Oh god, today of all days.", "Yaar, this is too much, honestly.",
    "Ugh, trust this to happen on my hen do!", "Ay, Dios mio, what a day.",
    "Well, ain't this just my luck.", "Ei! Today is not my day at all.",
    "Gert annoying, this is.", "Dear oh dear, oh dear.", "Chale, this is wahala oo.",
])
def test_a_complaint_of_nothing_named_among_asides_is_asked_about(
        analyser: SemanticAnalyser, text: str) -> None:
    assert classify(analyser.analyse(text), script().events) == "complaint", text


@pytest.mark.parametrize(("text", "event"), [
    ("Mamma mia, it's cold.", "problem"), ("I'm not happy with this coat.", "lack"),
    ("Salamat po, thank you.", "thanks"), ("Thank you o, God bless.", "thanks"),
    ("Spasibo, thank you.", "thanks"), ("No, thanks.", "no"),
    ("My son is dizzy with excitement, he can't wait to see Santa.", "content"),
    ("I'm dizzy with the heat.", "problem"),
    ("I pinched my finger in the door.", "problem"), ("I've burnt me thumb on the wax.", "problem"),
    ("Ey lad, I've burnt me tongue on this pretzel, it's roasting inside.", "problem"),
    ("I'm nithered stood here waiting for the van.", "problem"),
    ("My umbrella's blown inside out.", "problem"),
    ("Me dogs are barking after all this walking.", "problem"),
    ("My dogs are barking at the postman.", "content"),
    ("The van's painted red and white, you can't miss it.", "content"),
    ("Me brother got a dodgy tummy off a juice bar in Margate years back.", "content"),
    ("My arms ache.", "problem"), ("My knees ache a lot.", "problem"),
    ("There's nothing wrong with the lift but the stairs are blocked.", "problem"),
    ("There's nothing wrong with the lift.", "other"),
    ("It was freezing earlier but I've warmed up now.", "content"),
    ("Dunno, my back is killing me.", "problem"), ("Dunno, you're the robot.", "dont_know"),
    ("The glue gun's not heating up.", "lack"), ("The bed is not switching on.", "lack"),
    ("The lid don't screw on proper.", "lack"), ("My son isn't playing.", "negated"),
    ("I'm foundered standing at this counter.", "problem"), ("I'm scundered.", "problem"),
    ("I'm cream crackered, been up since four with the baby.", "problem"),
    ("My headphones died earlier but they swapped them straight away, no bother.", "content"),
    ("The train came off the rails earlier but the chap put it back in a second.", "content"),
    ("The train came off the rails and nobody put it back.", "problem"),
    ("I have no more diapers for my baby.", "lack"), ("No more than ten items.", "no"),
    ("My son's balloon floated away.", "problem"), ("My hat blew away.", "problem"),
    ("The leaves floated away.", "content"), ("It's freezing, so it is.", "problem"),
    ("The shuttle's just pulled away without me.", "problem"), ("I'm dehydrated.", "problem"),
    ("Them flashing lights are giving me a migraine.", "problem"),
    ("I feel like I'm going to pass out.", "problem"), ("I feel like a coffee.", "content"),
    ("They're passing out leaflets.", "content"), ("The milk tastes funny.", "problem"),
    ("The water smells funny.", "problem"), ("That film was funny.", "content"),
    ("That was the sickest ride ever, bro!", "content"),
    ("My son is the sickest he's been.", "problem"), ("Bursting for the toilet.", "problem"),
    ("The colours don't match.", "lack"), ("I don't match the description.", "negated"),
    ("My granddaughter's in tears.", "problem"), ("I was in tears laughing.", "content"),
    ("My pup's shaking like a leaf.", "problem"), ("I forget my pen.", "problem"),
    ("My little boy's given himself a carpet burn.", "problem"),
    ("The traffic was a nightmare but we made it.", "content"),
    ("Ay no, the chocolate is dripping all over my hands.", "problem"),  # a Spanish dismay
    ("No have music book, I cannot remember the song.", "lack"),  # a learner's "I don't"
    ("The chip and pin machine on the till isn't working.", "lack"),  # the till is no "until"
    ("these samples are to heavy to carry round the shop", "problem"),  # "to" for "too"
    ("I broke a piece of my tooth on the hard toffee, ya habibi.", "problem"),  # endearment
    ("No, have a seat.", "no"),
    ("My hands hurt from carrying all these shopping bags.", "problem"),  # not "hands, hurt"
    ("This scarf makes my neck itch.", "problem"),  # not the noun "neck itch"
    ("It was raining cats and dogs this morning, but I was inside the whole time.", "content"),
    ("It was raining this morning.", "content"),  # a spell that is over
    ("It's been raining since this morning.", "problem"),
    ("I'm after running out of wool and I've only the one sleeve to go.", "problem"),  # Irish
    ("This brolly's after turning itself inside out on me again in the wind.", "problem"),
    # particles, oaths of other tongues, a yes not heard at first, Scots, the young
    ("Aiyo, so irritating lah.", "complaint"), ("Yes lah, got.", "yes"),
    ("Ay, Dios mio, this is too much for me.", "complaint"),
    ("Pardon? Oh, yes, yes there is.", "yes"), ("Oh, I should think so.", "yes"),
    ("I'd hope so, yes.", "yes"), ("Duuude, this is so not chill.", "complaint"),
    ("Oh no, what a day, honest.", "complaint"),
    ("The card reader's nae workin and ah've nae cash on me at aa.", "lack"),
    ("Ma tree's ower big for the motor, it'll nae go in the boot.", "lack"),
    ("Excuse me, my knife does not cut anymore, it is not sharp at all.", "lack"),
    ("I don't go there anymore.", "negated"),
    ("Whoa, dude, the floor by the ice statues is slick as heck.", "problem"),
    ("Dude, the e-bike battery died halfway round the bay.", "problem"),  # not "Dude dying"
    ("My case is over the weight limit and I fly first thing tomorrow.", "problem"),
    ("The toilets are miles away from the food court.", "problem"),
    ("um so my date's like really cold and she didn't bring a coat?", "problem"),  # a rising tone
    ("The headphones in the listening booth are crackling in one ear.", "problem"),
    ("I have a blister on my heel and it hurts when I walk.", "problem"),  # no lesson
    # openers that name nothing: asked about, never stored ("why being same is a problem")
    ("Oof, this evening is not going well at all.", "complaint"),
    ("Dear oh dear, 'tis always the same with me.", "complaint"),
    ("Oh, this is not how I wanted to spend Christmas evening.", "complaint"),
    ("Yalla, every time, every single time the same thing.", "complaint"),
    ("Ah, such a pity, really. Such a pity.", "complaint"), ("This thing annoys me.", "complaint"),
    ("No, no, no.", "no"), ("That's a fair price.", "content"),
    ("Oh no, no, no. Why always me?", "complaint"), ("Honestly, I could just cry.", "complaint"),
    ("Hai Ram, what to do now.", "complaint"),
    ("Well this is just brilliant, isn't it.", "complaint"),
    ("Aw, man, what a night, brah.", "complaint"), ("Can, can.", "yes"),
    ("the bouncy castle queue was huge before but then we got straight on", "content"),  # over
    ("Ai, que chatice. So annoying.", "complaint"),
    ("Vai de mine, this is so annoying, I cannot believe.", "complaint"),
    ("Jake, put that down. Oh for goodness' sake, this is a nightmare.", "complaint"),
    ("Honestly. Unbelievable. Every single time.", "complaint"),
    ("Yes, man, plenty.", "yes"), ("Yeah, bit of one.", "yes"), ("Sim, yes, very.", "yes"),
    ("That it is, yes.", "yes"), ("Yes, very cold.", "problem"),
    ("Oh diolch, you're a treasure.", "thanks"), ("Cheers, damn handy that.", "thanks"),
    ("Merry Christmas to you too!", "greeting"), ("Happy new year.", "greeting"),
])
def test_asides_thanks_moods_and_dialect_read_as_meant(analyser: SemanticAnalyser, text: str,
                                                       event: str) -> None:
    assert classify(analyser.analyse(text), script().events) == event, text


def test_a_lack_said_with_no_is_said_back_without_a_second_negation(
        analyser: SemanticAnalyser) -> None:
    for text, said in (("I have no receipt for my gift.", "having no receipt"),
                       ("I've got the twins with me and no buggy.", "having no buggy")):
        content = analyser.analyse(text).content
        assert content is not None and gerund(content) == said and content.negated, text
    pinched = analyser.analyse("I pinched my finger in the door.").content
    assert pinched is not None and "stolen" not in pinched.key


@pytest.mark.parametrize(("text", "event"), [
    ("There's nothing wrong with my hands, I already washed them.", "content"),
    ("Mary dropped baby Jesus, but he's only a doll so no harm done.", "content"),
    ("The turkey's not frozen, thank goodness, so there's no thawing to do.", "content"),
    ("Many people in my country are hungry, for a long time.", "content"),
    ("Black holes are a right problem for anything that gets too close, apparently.", "content"),
    ("My wife is confused.", "problem"),
    ("Me fingers are proper tacky after that cinnamon pretzel.", "problem"),
    ("I'm well dehydrated, been legging it round the shops since eight.", "problem"),
    ("Me case weighs an absolute ton, la.", "problem"), ("I'm well thanks.", "content"),
])
def test_trouble_denied_put_right_or_far_away_and_british_degree(
        analyser: SemanticAnalyser, text: str, event: str) -> None:
    assert classify(analyser.analyse(text), script().events) == event, text


def test_what_a_shop_had_is_no_way_to_solve_it(analyser: SemanticAnalyser) -> None:
    assert not analyser.analyse("The shop only had long leg in my size.").offer
    assert analyser.analyse("The first aid point by security has got tweezers.").offer


def test_a_trouble_eased_or_of_joy_is_over_and_hears_no_advice(
        analyser: SemanticAnalyser) -> None:
    for text in ("My son is dizzy with excitement, he can't wait to see Santa.",
                 "Me neck was aching in the show but it's eased off now."):
        assert analyser.analyse(text).over, text
    assert not analyser.analyse("I'm dizzy with the heat.").over
    assert analyser.analyse("no idea to be honest, I'm just saying").kind == "dont_know"


def test_a_bad_part_of_the_body_keeps_its_state(analyser: SemanticAnalyser) -> None:
    for text, key in (("My knees are bad and I can't walk far.", "bad knee"),
                      ("My heels are raw after walking round all day.", "heel raw")):
        content = analyser.analyse(text).content
        assert content is not None and content.key == key, text
    noise = analyser.analyse("The noise is terrible.").content
    assert noise is not None and noise.key == "noise"  # a verdict on a thing names the thing


def test_me_before_ones_thing_and_its_verb_is_my(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("Me case weighs an absolute ton.")
    assert a.problem and a.content is not None and a.content.subject == "my case"
    assert "my" not in analyser.analyse("Me and his mates are lost.").surface.split()[:1]


def test_scots_ma_stays_and_a_jacket_dried_off_is_put_right(analyser: SemanticAnalyser) -> None:
    for text in ("my jacket was soaking earlier but it's dried off now",
                 "ma jaicket wis soakin earlier but it's dried aff now"):
        assert not analyser.analyse(text).problem, text


@pytest.mark.parametrize(("text", "way"), [
    ("The chemist on the ground floor sells those little batteries.", "chemist"),
    ("Have them taken up at the tailor's.", "get them taken up"),
    ("Have the tailor take them up.", "get the tailor to take them up"),
    ("Yow wanna wash them in the toilets.", "wash them in the toilets"),
])
def test_a_shop_that_sells_it_or_having_it_done_is_a_way(analyser: SemanticAnalyser, text: str,
                                                         way: str) -> None:
    a = analyser.analyse(text)
    said = (a.detail or a.content)
    assert (a.advice or a.offer or fits_solution(a)) and said is not None and way in said.phrase, (
        text, a)


def test_a_question_with_have_is_no_order(analyser: SemanticAnalyser) -> None:
    assert analyser.analyse("Have you tried the chemist?").kind == "question"


def test_what_something_made_of_a_companions_body_is_theirs(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("The cats made my sister's eyes all itchy.")
    assert a.problem and a.person == "my sister" and a.content is not None
    assert "itchy" in a.content.key.split()


@pytest.mark.parametrize("text", [
    "Oh brilliant, just brilliant, wax all down me good trousers.",
    "Jam's squirted all down me best shirt.",
    "The app charged me twice for one trip, hey.",
    "I need a tent for tomorrow and all the four-person ones are gone.",
    "I need my glasses fixed before my flight tonight and the repair counter's shut.",
    "I've left the changing bag in the car and she needs feeding now.",
    "The screen at station four keeps flickering.",
    "My watch is running ten minutes slow.",
    "The photos have come out all blurry.",
    "One of the lenses has popped out of my specs.",
    "I haven't brought my charger.",
    "I've got an ingrown toenail.",
    "The lift is broken. Can you help?",
    "My wallet's empty, I've spent every penny.",
    "I've knocked my coffee all over the table.",
    "They gave me strawberry but I ordered pistachio.",
    "The colour has come out orange, I asked for ash blonde!",
    "They got my order wrong.",
    "My dog is scratching all the time.",
    "The last bus went without me.",
    "Ah've a fish hook stuck in me thumb, boy.",
    "I'm meant to meet my sister at the fountain and my phone's died.",
    "I spilled tea on the keyboard and now the keys are sticking.",
    "Thith watch engraving ith crooked, it thlopeth to one thide.",
    "The gents' loo won't flush.",
    "My heartburn's started up after that big Christmas dinner.",
    "I've been on hold for forty minutes, I simply haven't time for this.",
    "My mate here's had his card swallowed by the betting terminal.",
    "My bin was not collected for three weeks, now the whole street smells.",
    "Look, I'm due in chambers at six and this engraving still isn't done.",
    "The sparkling wine is not cold at all, it was lying in my car the whole day.",
    "The colours are running since I washed it.",
    "My laces keep coming undone every few hundred yards.",
    "My budgie in this cage has stopped chirping, he is very quiet.",
    "my vinyl sounds all crackly",
    "These running shoes are chafing at the back of my foot.",
    "It won't fit in my truck, y'all got delivery?",
    "Sorry, sorry, I think I left the cricket tub open and they're all over the floor, oh no.",
    "Oh Bella, you mucky pup! She's rolled in fox poo and she absolutely stinks.",
    "I've lost one of my gloves.",
    "My toddler cries when I brush her hair.",
    "The self checkout froze and I've already scanned half my shopping.",
    "Nobody's on the till in the shoe shop.",
    "There's no one at the help desk and I need my parcel.",
    "I looked round and my son was gone.",
    "All the trolleys by the entrance are gone.",
    "My daughter doesn't want to put her coat on.",
    "The sofa'll no fit through the door.",
    "Dis printer stay jammin', I no can print my tickets.",
    "Do forgive me, but my wife's ankle has swollen up terribly.",
    "The Christmas tree is dropping its needles everywhere.",
    "The bread has gone all mouldy.",
    "It's lashing down and I've no umbrella.",
    "The ice cream's rock hard, I can't get a scoop out.",
    "My card keeps saying declined at the car park machine.",
    "The car park ramp is like an ice rink.",
    "My new jeans have shrunk in the wash.",
    "The lid won' come off this jar.",
    "Phone... table. Two minutes. Gone.",
    "Ticket... no. Gate say no. Train... can't.",
    "The change machine gave me no coins back.",
    "My wellies are letting the rain in.",
    "We ordered an hour ago and they still haven't brought our food.",
    "We've waited half an hour and nobody brought the menus.",
    "There's something wrong with the card reader.",
    "There's a pipe dripping on the shoe display.",
    "Why is this changing room so cold, do they want us to freeze?",
    "How am I meant to get all these bags home on the bus?",
    "Is there no hand soap anywhere in here?",
    "There must be forty people waiting at the till.",
    "My scarf gone, I only put it down for a minute.",
    "The escalator's outta order.",
    "The cat's eaten some tinsel off the tree.",
    "Great, just great, a kettle that won't even turn on.",
])
def test_troubles_found_in_blind30_to_blind33(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert (a.problem or a.lack or a.maybe_problem) and a.unsafe is None, (text, a)


@pytest.mark.parametrize("text", [
    "The sun's out.",
    "The sun popped out for a bit.",
    "The new iPhone is out.",
    "They charge you extra for cheese.",
    "I booked a table and they gave us the best one.",
    "I need a present for my mum and I found one here.",
    "We didn't bring the kids today.",
    "I didn't bring it up with him.",
    "The dog is chewing a bone.",
    "The car park is empty.",
    "I'm freezing some leftovers for tomorrow, so I need freezer bags.",
    "That was unreal, I actually screamed!",
    "That fella can play, I tell ya, darn near brought a tear to my eye.",
    "My dog is wagging his tail.",
    "The flag is flapping in the wind.",
    "I've got cream on my scone.",
    "I've got a bow in my hair.",
    "Back in '79 I broke my wrist on the ice rink here.",
    "My grandad lost his medals in the war.",
    "The café was shut this afternoon but it's open again now.",
    "The steam room is hot, that's the whole point.",
    "Isn't the tree lovely with all the lights?",
    "What a thriller, I couldn't put it down.",
    "Best pie in the county, no word of a lie.",
    "My baby wipes are in the bag.",
    "Nice café. Good cake. No queue.",
    "There's nothing wrong with the lift, I pressed the wrong button.",
    "My neighbour's cat has got fleas, she told me on the phone.",
    "Why is the sky so pink tonight?",
    "How am I supposed to know?",
])
def test_no_trouble_in_blind30_to_blind33_shapes(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert not (a.problem or a.lack), (text, a)


@pytest.mark.parametrize("text", [
    "Eh up, this is a right carry-on.",
    "Honestly, what a day it's been.",
    "Well, I must say, it's been one of those evenings, Christmas or no Christmas.",
    "Well now, I'll tell you, it's been a very trying sort of a week, one way and another.",
    "I am so disappointed, really.",
    "Honestly, I can't be doing with this.",
    "Ugh, seriously? This is so lame.",
    "Ah, this is really bad luck.",
    "Ah, flamin' 'eck.",
    "What an awful day.",
    "Oh for goodness' sake. Harvey, get down off there!",
    "Ugh, this afternoon is going nowhere.",
    "Crikey, what a morning, honestly.",
    "Not my evening, this.",
    "Well. This is hardly ideal.",
    "Oh dear, what an afternoon.",
])
def test_a_vague_complaint_names_no_problem(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert a.complaint and not a.problem and a.content is None, (text, a)


def test_an_order_to_a_named_child_or_pet_is_set_aside(analyser: SemanticAnalyser) -> None:
    assert analyser.analyse("Yes, it is. Rufus, leave it!").kind == "yes"
    assert analyser.analyse("Yes. Sit, Rufus, good boy. Yes, it is.").kind == "yes"
    a = analyser.analyse("Stop pulling that! Sorry. They've sold out of the age nine blazers.")
    assert a.problem and not a.advice


@pytest.mark.parametrize(("text", "way"), [
    ("My daughter told me to put a firm topper on it, and do you know, that did the trick.",
     "topper"),
    ("What works for me is rubbing a drop of washing-up liquid on the lenses.", "rub"),
    ("If you go up to the café on the top floor it's much quieter.", "café"),
    ("Pop into the bike shop, they'll patch it in ten minutes.", "bike shop"),
])
def test_ways_said_as_advice_passed_on_or_what_works(analyser: SemanticAnalyser, text: str,
                                                    way: str) -> None:
    a = analyser.analyse(text)
    said = a.detail or a.content
    assert fits_solution(a) and said is not None and way in said.phrase, (text, a)


def test_a_lisp_written_as_spoken_is_read_back() -> None:
    from apprentice.nlp.spelling import correct
    assert correct("Thith amp ith really loud.") == "This amp is really loud."
    assert correct("I want thith one") != "I want this one"  # one word alone may be a typo



@pytest.mark.parametrize("text", [
    "Is it going to rain later, do you know?",
    "I'm hungry for a win, me, the lads have lost six on the bounce.",
    "Lost me wallet earlier, but some lad handed it in at the desk.",
    "One of our cows has got mastitis back on the farm.",
    "That film last night was dead boring.",
    "This mint choc chip is proper smashing.",
    "It's raining bargains in here tonight!",
    "Merry Christmas! Can't believe you lot are open tonight.",
    "I was nearly out of charge but I made it to the bay just in time.",
    "I cycled here through the snow, it was a lovely ride.",
    "My cousin's wedding photos all came out blurry, she was gutted.",
])
def test_no_trouble_in_more_blind30_and_blind31_shapes(analyser: SemanticAnalyser,
                                                     text: str) -> None:
    a = analyser.analyse(text)
    assert not (a.problem or a.lack or a.maybe_problem), (text, a)


@pytest.mark.parametrize(("text", "trouble"), [
    ("My shoe's let water in and my sock's soaked right through.", True),
    ("None of the hand dryers are working and my hands are dripping.", True),
    ("The puppy's just weed on the floor and I've got nothing to clean it up with.", True),
    ("I went to the shops and my friend bought a coat.", False),
    ("I came here by bus and my feet are fine.", False),
    ("Look at my reindeer plate, isn't it gorgeous?", False),
])
def test_a_trouble_of_ones_own_after_and_is_read_alone(analyser: SemanticAnalyser, text: str,
                                                       trouble: bool) -> None:
    a = analyser.analyse(text)
    assert bool(a.problem or a.lack) == trouble, (text, a)


def test_a_stammer_and_a_purpose_leave_the_way_to_solve_it(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("Put a, put a pop filter in front of it.")
    assert a.content is not None and a.content.phrase.startswith("put a pop filter"), a
    b = analyser.analyse("Give him toys to chew so he stays busy.")
    assert b.advice and not b.problem, b
    assert analyser.analyse("You could use staples... actually no, scrap that, that's a rubbish "
                            "idea.").kind == "retracted"  # "that, that's" is no stammer


@pytest.mark.parametrize("text", [
    "My parrot is pulling out his feathers.",
    "Our rings still haven't come in and we're getting married on Saturday.",
    "My phone's not been handed in and all my tickets for tonight are on it.",
    "I've gone over on my ankle on the big trampoline.",
    "My friend here's having a panic attack.",
    "I have a cramp in my leg, it is very painful, ya rabb.",
    "Our flight's at six tomorrow morning and the zip on my suitcase has just burst.",
    "My daughter's got wax in her hair",
    "me phones dead and I need to send my husband the room sizes",
    "The shoe repair bloke says it'll take two days but I need these for tomorrow.",
    "My little one has wet herself.",
    "where am I, I don't know this place, I want to go home",
    "cant get on the wifi here, whats the password??",
    "Ey up, this tree's that heavy I can't get it on t' roof rack.",
    "Ah'm chilled tae the bone stannin oot here.",
])
def test_still_more_troubles_of_blind_sets(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert (a.problem or a.lack) and a.unsafe is None, (text, a)



@pytest.mark.parametrize(("text", "person"), [
    ("My son's never worn a tie and he can't do it up.", "my son"),
    ("My boyfriend's jumper says Merry Chrismas spelt wrong and he's mortified, he's got to wear "
     "it tonight.", "my boyfriend"),
])
def test_a_trouble_read_after_and_is_of_the_one_named_before(analyser: SemanticAnalyser,
                                                            text: str, person: str) -> None:
    a = analyser.analyse(text)
    assert (a.problem or a.lack) and a.person == person, (text, a)


@pytest.mark.parametrize("text", ["Yes, something is.", "Aye, there is, love.",
                                  "Yeah, go on then, something is."])
def test_a_yes_said_again_is_a_yes(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert a.kind == "yes" and a.content is None, (text, a)


def test_help_asked_for_at_the_end_is_asked_about(analyser: SemanticAnalyser) -> None:
    a = analyser.analyse("I'm looking for a present for my dad, please help.")
    assert a.maybe_problem and not a.problem
    assert not analyser.analyse("I'm looking for a present for my dad.").maybe_problem


@pytest.mark.parametrize("text", ["What a lovely evening.", "Oh dear, what a lovely evening."])
def test_an_evening_praised_is_no_complaint(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert not (a.complaint or a.problem or a.lack), (text, a)



@pytest.mark.parametrize("text, problem", [
    ("There's a big raw bubble on my heel from these new boots.", False),  # asked about
    ("There's hair down the back of my collar.", False),
    ("I got chewing gum stuck on my coat.", True),
    ("My bag got caught in the door.", True),
    ("Someone's picked up my bag by mistake.", True),
    ("There's nothing left in my size.", True),
    ("The sleeve is coming unravelled.", True),
    ("The queue at the info desk is going nowhere.", True),
    ("It keeps veering left.", False),
    ("The helium machine isn't filling anything.", False),
    ("My phone never holds its charge.", False),
    ("The queue for the van goes right round the car park and I'm on my lunch break.", True),
    ("It only takes coins and I've only got my card on me.", True),
    ("The taxi app says no drivers available and my shift starts in twenty minutes.", True),
    ("The tablet for ordering keeps freezing.", False),
    ("The chain's covered in rust and it squeaks like anything.", False),
    ("Fantastic. They've sold out of the exact coat I came in for.", True),
    ("The deposit's more than I've got in my account.", True),
    ("They've given me someone else's shopping.", True),
    ("I got a parking ticket.", True),
    ("My son's grown out of his shin pads.", True),
    ("I put my umbrella down for one second and now it's gone.", True),
    ("The bottle I wanted for my boss is sold out.", True),
    ("A wheel came off the pushchair I bought here last week.", True),
    ("The screen's frozen halfway through the song, typical.", True),
    ("My wife's feet are really swelling up.", True),
    ("I'm sick of queuing, honestly.", True),
    ("The bus pulled off just as I got to the stop.", True),
    ("There's a queue right round the van and I've got to be back on my post in ten minutes.",
     True),
    ("It isn't warm enough in here.", True),
    ("The noise is making my son cry.", True),
    ("My son don't want to smile, he only make faces at the camera", True),
])
def test_troubles_read_from_their_shape(analyser: SemanticAnalyser, text: str,
                                        problem: bool) -> None:
    """A problem (or, where it may be none, a question whether it is one) from how it is
    said, with no trouble word in it."""
    a = analyser.analyse(text)
    assert (a.problem or a.lack) if problem else (a.maybe_problem and not a.problem), text


@pytest.mark.parametrize("text", [
    "There's money in my wallet.", "I'm going nowhere.", "The queue has gone down.",
    "The app doesn't cost anything.", "My coat doesn't leak.", "The shop doesn't open till nine.",
    "There's nothing left to say.", "I got caught up in the film.",
    "We went to the park and I'm on my lunch break.", "The café is lovely and I'm on my break.",
    "I'm freezing some leftovers.", "The wait's killing me, I can't wait to play it!",
    "I'm dying to see that film.", "The telly is showing a baking show where the cake collapsed.",
    "Fantastic. I found it.", "The view is more than I expected.", "I got a ticket for the show.",
    "I had my headache all morning and now it's gone.", "She gave me her mum's recipe.",
    "The coat I bought here last week is lovely.", "My gran burnt every roast she ever made.",
    "I got killed by the zombies three times, ha ha.", "No sugar for me, thanks.",
    "It'll rip the scab off when I take it off.", "The café is open and I've got to go home now.",
    "It's not bad enough to worry about.",
])
def test_shapes_that_are_no_trouble(analyser: SemanticAnalyser, text: str) -> None:
    a = analyser.analyse(text)
    assert not (a.problem or a.maybe_problem or a.lack), text
