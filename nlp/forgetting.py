"""Things one came out without or left somewhere, and what one has just noticed, said in the
words the semantic analyser reads as a problem.

People rarely say "I forgot my purse". They say "my purse is at home", "I've come out without
his nappies" or "I've just realised my purse is at home". Each function below returns the
text said plainly ("I've left my purse at home", "I forgot his nappies", "my purse is at home"),
or None when the sentence is not of that shape; the analyser parses the plain text again.
"""

from __future__ import annotations

from spacy.tokens import Doc, Token

from apprentice.nlp.lexicon import lexicon

# Where a thing of one's own is left behind ("at home", "in the car", "on the bus").
LEFT_BEHIND = frozenset({"home", "car", "bus", "train", "taxi", "house", "office", "work",
                         "hotel", "flat", "van", "locker"})
# Verbs of noticing a trouble just now: what was noticed is what is said.
NOTICING = frozenset({"realise", "realize", "notice", "discover", "twig", "clock", "spot"})
# Verbs of setting out, after which "without my X" is a thing forgotten.
SETTING_OUT = frozenset({"come", "leave", "go", "head", "set", "rush", "run", "turn", "arrive",
                         "get", "dash", "nip", "pop", "walk", "drive"})


def _subject(verb: Token) -> Token | None:
    return next((c for c in verb.children if c.dep_ in ("nsubj", "nsubjpass")), None)


def _negated(verb: Token) -> bool:
    return any(c.dep_ == "neg" for c in verb.children)


def _a_thing(token: Token) -> bool:
    """A noun for a thing, not a person or a pet ("my purse", not "my husband")."""
    words = lexicon()
    return token.pos_ in ("NOUN", "PROPN") and token.lemma_.lower() not in (
        words.people | words.pets) and token.lower_ not in words.people | words.pets


def noticed(doc: Doc) -> str | None:
    """ "I've just realised my purse is at home" said as "my purse is at home": what the
    speaker has just noticed, realised or found out is what they mean."""
    for verb in doc:
        subject = _subject(verb)
        found_out = verb.lemma_ == "find" and any(c.dep_ == "prt" and c.lower_ == "out"
                                                  for c in verb.children)
        main = verb.dep_ == "ROOT" or verb.dep_ == "conj" and verb.head.dep_ == "ROOT"
        if not main or subject is None or subject.lower_ not in ("i", "we") or \
                not (verb.lemma_ in NOTICING or found_out) or _negated(verb):
            continue
        said = next((c for c in verb.children if c.dep_ == "ccomp" and c.i > verb.i), None)
        if said is None or said.i == min(t.i for t in said.subtree):
            continue  # nothing noticed, or no one it is about ("I realised, sorry")
        start = min(t.i for t in said.subtree)
        while start < len(doc) and doc[start].dep_ == "mark":  # "that"
            start += 1
        before = doc[:min(t.i for t in verb.subtree)].text_with_ws if verb.dep_ == "conj" \
            else ""  # "I've filled a whole trolley and " ...
        return before + doc[start:].text
    return None


def left_at(doc: Doc) -> str | None:
    """ "My keys are at home" said as "I've left my keys at home": a thing of one's own is
    where it is no use to one."""
    for be in doc:
        subject = _subject(be)
        if be.lemma_ != "be" or subject is None or not _a_thing(subject) or _negated(be) or \
                doc[-1].lower_ == "?":
            continue
        owner = next((d.lower_ for d in subject.children if d.lower_ in ("my", "our")), None)
        where = next((c for c in be.children if c.dep_ == "prep" and c.lower_ in (
            "at", "in", "on") and any(o.lemma_.lower() in LEFT_BEHIND for o in c.children
                                      if o.dep_ == "pobj")), None)
        if owner is None or where is None:
            continue
        who = "I've" if owner == "my" else "we've"
        thing = doc[min(t.i for t in subject.subtree):subject.i + 1].text
        rest = doc[where.i:].text
        return f"{doc[:min(t.i for t in subject.subtree)].text_with_ws}{who} left " \
               f"{thing[0].lower() + thing[1:]} {rest}"
    return None


def went_without(doc: Doc) -> str | None:
    """ "I've come out without his nappies" said as "I forgot his nappies": set out without a
    thing one needs (not "without my husband", nor "without a care")."""
    for verb in doc:
        subject = _subject(verb)
        if verb.lemma_ not in SETTING_OUT or subject is None or \
                subject.lower_ not in ("i", "we") or _negated(verb):
            continue
        without = next((c for c in verb.children if c.dep_ == "prep" and c.lower_ == "without"),
                       None)
        thing = next((o for o in without.children if o.dep_ == "pobj"), None) \
            if without is not None else None
        if thing is None or not _a_thing(thing) or thing.lemma_.lower() in ("care", "problem",
                                                                            "hitch", "issue"):
            continue
        start = min(t.i for t in (subject, *(c for c in verb.children if c.dep_ in (
            "aux", "advmod") and c.i < verb.i)))
        end = max(t.i for t in without.subtree)  # type: ignore[union-attr]
        said = " ".join(t.text for t in thing.subtree)
        tail = doc[end + 1:].text
        gap = "" if not tail or doc[end + 1].is_punct else " "
        return f"{doc[:start].text_with_ws}{subject.text} forgot {said}{gap}{tail}"
    return None
