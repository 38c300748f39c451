"""What `apprentice kb` and the chat's `/kb` and `/why` say about the knowledge base.

Every function returns the text to show; none prints, so the command line and the chat console
share them. The ASP compiler and the language normaliser are passed in (see
`apprentice.kb_command` for how they are found), so listing knowledge loads neither spaCy nor the
compiler. `why` explains with the chain the ASP reasoner returns: what is reached, how deep and
what is suggested are decided in the encoding (rules/knowledge.lp), never here.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence
from datetime import datetime

from apprentice.knowledge.graph import Normaliser, build_graph, find_concept
from apprentice.knowledge.records import CONSEQUENCE, IMPORTED, ORIGIN, Equivalence, TripleRecord
from apprentice.knowledge.store import KnowledgeBase, KnowledgeError
from apprentice.knowledge.trust import TrustPolicy
from apprentice.rules.planner import Planner
from apprentice.rules.reasoner import Reasoning
from apprentice.rules.schema import Exposure, Situation

RuleCompiler = Callable[[TripleRecord], str]
# Given the triples and a concept key, the reasoner's answer for someone who states the concept:
# its suggestion and the chain it followed.
Decider = Callable[[Sequence[TripleRecord], str], Reasoning]


# What a triple's cause is to its problem, in words (`kb show`).
RELATION_WORDS = {CONSEQUENCE: "consequence (what the problem leads to)",
                  ORIGIN: "origin (where the problem came from)"}


def _when(at: datetime) -> str:
    return at.strftime("%Y-%m-%d %H:%M")


def chain_text(triple: TripleRecord) -> str:
    """problem → cause → solution, as the robot would say each part; a cause that is where
    the problem came from (its origin) is shown with ← : "my back hurting ← carrying heavy
    bags → use a trolley"."""
    solution = triple.solution.label if triple.solution else "?"
    arrow = "←" if triple.origin else "→"
    return f"{triple.problem.label} {arrow} {triple.cause.label} → {solution}"


def table(header: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    """Rows in aligned columns under a header; the last column is not padded."""
    cells = [list(map(str, header))] + [list(map(str, r)) for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(header))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines) + "\n"


def list_triples(kb: KnowledgeBase, include_retracted: bool = False) -> str:
    """The `kb list` table (and the chat's `/kb`): id, triple, who, when, support, context."""
    triples = kb.triples(include_retracted=include_retracted)
    if not triples:
        return "The robot has learned nothing yet.\n"
    rows = [[t.id, chain_text(t) + ("" if t.active else "  (retracted)"), _people(t),
             _when(t.created_at), t.support, ", ".join(t.contexts) or "-"] for t in triples]
    return table(["id", "problem → cause → solution", "who", "when", "support", "context"], rows)


def list_words(kb: KnowledgeBase) -> str:
    """The `kb words` table: the phrases learned to mean a known concept, with who said so."""
    words = kb.equivalences()
    if not words:
        return "The robot has learned no phrases yet.\n"
    rows = [[f"w{w.id}", w.phrase, w.concept.label, w.person, _when(w.at), w.robot or "-"]
            for w in words]
    return table(["id", "phrase", "means", "who", "when", "robot"], rows)


def word_text(word: Equivalence, meaning: str) -> str:
    """ "'parky' means being cold: Ada said so on 14 December 2026" (`meaning` as said)."""
    robot = f" to robot {word.robot}" if word.robot else ""
    return (f"'{word.phrase}' means {meaning}: {word.person} said so{robot} on "
            f"{word.at.day} {word.at:%B %Y}")


def forget_word(kb: KnowledgeBase, word_id: int,
                confirm: Callable[[str], bool] | None = None) -> tuple[bool, str]:
    """Forget a learned phrase after asking (unless `confirm` is None): from then on it is
    a new phrase again, and the robot asks what it means.

    Raises:
        KnowledgeError: there is no such phrase.
    """
    found = [w for w in kb.equivalences() if w.id == word_id]
    if not found:
        raise KnowledgeError(f"there is no learned phrase w{word_id} (kb words lists them)")
    text = word_text(found[0], found[0].concept.label)
    if confirm is not None and not confirm(f"Forget w{word_id}: {text}?"):
        return False, "Nothing was forgotten.\n"
    kb.forget_meaning(word_id)
    return True, f"Forgot w{word_id}: {text}. The robot will ask again what it means.\n"


def _people(triple: TripleRecord) -> str:
    """Who taught the triple, in the order they did (confirmers count in support only)."""
    names = dict.fromkeys(c.person for c in triple.credits if c.part != "confirmation")
    return ", ".join(names) or "unknown"


def _credit_lines(triple: TripleRecord, indent: str = "  ") -> list[str]:
    lines = []
    for credit in triple.credits:
        said = f'  "{credit.said}"' if credit.said else ""
        part = "confirmed" if credit.part == "confirmation" else credit.part
        robot = f", robot {credit.robot}" if credit.robot else ""
        robot += _channel(credit.channel)
        lines.append(f"{indent}{part + ':':11} {credit.person}, {_when(credit.at)}{robot}{said}")
    return lines


def _channel(channel: str | None) -> str:
    """Where a credit came from, when not from its person alone."""
    if channel is None:
        return ""
    if channel.startswith(IMPORTED):
        return f", imported from {channel.removeprefix(IMPORTED)}"
    return f", {channel}"  # "console entrance 3f2a9c1e": one console session


def _review(triple: TripleRecord, trust: TrustPolicy | None) -> str:
    """Whether an operator reviewed it: approved (by whom), taught by someone trusted, or not."""
    if triple.approved_at is not None:
        return f"approved by {triple.approved_by} on {_when(triple.approved_at)}"
    trusted = [c.person for c in triple.supporting() if trust and trust.is_trusted(c.person)]
    return f"trusted ({trusted[0]})" if trusted else "not reviewed (kb review, kb approve)"


def show_triple(kb: KnowledgeBase, triple_id: int,
                compile_rules: RuleCompiler | None = None,
                trust: TrustPolicy | None = None) -> str:
    """Everything about one triple: parts, utterances, confirmations, ASP rules, retraction.

    Raises:
        KnowledgeError: there is no such triple.
    """
    t = kb.triple(triple_id)
    out = [f"Triple #{t.id}: {chain_text(t)}",
           f"  learned:   {_when(t.created_at)}; support {t.support} ({t.support_words}); "
           f"context {', '.join(t.contexts) or '-'}",
           f"  reviewed:  {_review(t, trust)}",
           f"  relation:  {RELATION_WORDS[t.relation]}"]
    for part, concept in (("problem", t.problem), ("cause", t.cause), ("solution", t.solution)):
        if concept is not None:
            forms = "; ".join(kb.forms(concept.key))
            out.append(f"  {part + ':':10} {concept.phrase}  [key {concept.key!r}]"
                       + (f"  said as: {forms}" if forms else ""))
    out += ["Provenance (who said what, when):", *_credit_lines(t)]
    if not any(c.part == "confirmation" for c in t.credits):
        out.append("  (never confirmed by anyone else)")
    if t.retracted_at is not None:
        out.append(f"RETRACTED on {_when(t.retracted_at)}: {t.retracted_reason}. "
                   "It is kept here but no longer compiled into rules.")
    out.append("ASP rules compiled from it:")
    if t.retracted_at is not None:
        out.append("  (none: retracted triples are not compiled)")
    elif compile_rules is None:
        out.append("  (the ASP compiler is not available)")
    else:
        out += ["  " + line for line in compile_rules(t).splitlines()]
    return "\n".join(out) + "\n"


def reasoning_for(triples: Sequence[TripleRecord], key: str,
                  exposure: Exposure | None = None) -> Reasoning:
    """What the ASP reasoner answers someone who states a concept: suggestion and chain."""
    planner = Planner(triples, exposure or Exposure())
    return planner.reason(Situation("someone", said=((key, True),)), explain=True)


def why(kb: KnowledgeBase, text: str, normalise: Normaliser | None = None,
        decide: Decider | None = None) -> str:
    """Why the robot would suggest something for what a person says (the chat's `/why`).

    Args:
        kb: the knowledge base.
        text: what a person says, e.g. "I am freezing".
        normalise: the dialogue's text -> canonical key function; None matches exact names.
        decide: the reasoner to ask; None: the ASP reasoner over the knowledge alone.
    """
    triples = kb.triples()
    graph = build_graph(triples)
    word = _learned_word(kb, text, normalise)
    if word is not None:  # a phrase learned to mean a known concept: explain that concept
        meant = word.concept.key
        normalise = lambda _text: meant  # noqa: E731
    try:
        node = find_concept(graph, text, normalise)
    except KnowledgeError:
        key = normalise(text) if normalise else None
        understood = f" (understood as {key!r})" if key else ""
        return f'The robot knows nothing about "{text}"{understood}, so it suggests nothing.\n'
    key = node.removeprefix("concept:")
    reasoning = (decide or reasoning_for)(triples, key)
    chain = reasoning.chain
    if not chain:  # the words name a solution: say what it is suggested for
        uses = [t for t in triples if t.solution and t.solution.key == key]
        return (f'"{text}" is something the robot suggests, not a problem; it suggests it for: '
                + "; ".join(f"#{t.id} {chain_text(t)}" for t in uses) + "\n")
    solutions = [link.triple.solution.label for link in chain if link.triple.solution]
    chosen = reasoning.suggestion
    if chosen is not None:
        others = [s for s in dict.fromkeys(solutions) if s != chosen.solution.label]
        suggestion = f"{chosen.solution.label} (#{chosen.triple.id})" + (
            f"; also known: {'; '.join(others)}" if others else "")
    else:
        suggestion = "nothing yet"
    out = [f'"{text}" is understood as: {graph.nodes[node]["label"]}  [key {key!r}]',
           *([_word_line(word)] if word is not None else []),
           "The robot would suggest: " + suggestion, "Because:"]
    top = min(link.depth for link in chain)
    for link in chain:
        t, level = link.triple, link.depth - top
        if not level:
            lead = "  "
        elif link.link:
            lead = "  " + "  " * level + f"└ and since {t.problem.label} is a problem: "
        else:
            lead = "  " + "  " * level + f"└ and for {t.cause.label}: "
        context = f"; context {', '.join(t.contexts)}" if t.contexts else ""
        out.append(f"{lead}#{t.id} {chain_text(t)}   (support {t.support}: "
                   f"{t.support_words}{context})")
        out += _credit_lines(t, indent="  " + "  " * level + "    ")
    return "\n".join(out) + "\n"


def review(kb: KnowledgeBase, trust: TrustPolicy | None = None) -> str:
    """`kb review`: what was learned and no operator approved yet, newest first, with who
    taught it, when it last changed and how well it is supported. Triples a trusted person
    supports (taught their solution, or confirmed them) count as reviewed."""
    waiting = [t for t in kb.triples() if t.approved_at is None
               and not any(trust and trust.is_trusted(c.person) for c in t.supporting())]
    if not waiting:
        return "Nothing is waiting for review.\n"
    waiting.sort(key=lambda t: (max((c.at for c in t.credits), default=t.created_at), t.id),
                 reverse=True)
    rows = [[t.id, chain_text(t), _people(t),
             _when(max((c.at for c in t.credits), default=t.created_at)), t.support_words]
            for t in waiting]
    return (f"{len(waiting)} triple{'s' if len(waiting) != 1 else ''} not reviewed "
            "(approve with `kb approve ID`, retract with `kb forget ID`):\n"
            + table(["id", "problem → cause → solution", "who", "last taught", "support"], rows))


def approve(kb: KnowledgeBase, triple_id: int, by: str, at: datetime) -> str:
    """`kb approve ID`: record that `by` reviewed and approved a triple.

    Raises:
        KnowledgeError: there is no such triple, or it is retracted.
    """
    triple = kb.triple(triple_id)
    if not triple.active:
        raise KnowledgeError(f"#{triple_id} is retracted; there is nothing to approve")
    kb.approve(triple_id, by, at)
    return f"Approved #{triple.id} {chain_text(triple)} (by {by}).\n"


def _learned_word(kb: KnowledgeBase, text: str,
                  normalise: Normaliser | None) -> Equivalence | None:
    """The phrase learned to mean a known concept that the text is, if any."""
    key = normalise(text) if normalise else None
    return kb.meaning(key) if key else None


def _word_line(word: Equivalence) -> str:
    from apprentice.nlp.concepts import gerund  # the language floor: loaded for `why` only

    return f"  because {word_text(word, gerund(word.concept))} (w{word.id})"


def stats(kb: KnowledgeBase) -> str:
    """Counts by kind, by person and by day; the most supported and the never-confirmed."""
    every = kb.triples(include_retracted=True)
    if not every:
        return "The robot has learned nothing yet.\n"
    active = [t for t in every if t.active]
    kinds = {part: len({getattr(t, part).key for t in active if getattr(t, part)})
             for part in ("problem", "cause", "solution")}
    contexts = {c for t in active for c in t.contexts}
    out = [f"{len(active)} active triples ({len(every) - len(active)} retracted): "
           + ", ".join(f"{n} {k}s" for k, n in kinds.items()) + f", {len(contexts)} contexts",
           ""]
    taught: Counter[str] = Counter()
    confirmed: Counter[str] = Counter()
    for t in active:
        for person in dict.fromkeys(c.person for c in t.credits if c.part != "confirmation"):
            taught[person] += 1
        confirmed.update(c.person for c in t.credits if c.part == "confirmation")
    people = sorted(set(taught) | set(confirmed), key=lambda p: (-taught[p], p))
    out.append("By person:")
    out.append(table(["person", "taught", "confirmed"],
                     [[p, taught[p], confirmed[p]] for p in people]).rstrip())
    out += ["", "By day:", _by_day(active).rstrip(), "", "Most supported:"]
    for t in sorted(active, key=lambda t: (-t.support, t.id))[:5]:
        out.append(f"  #{t.id} {chain_text(t)}   support {t.support}")
    never = [t for t in active if not any(c.part == "confirmation" for c in t.credits)]
    out.append(f"Never confirmed ({len(never)}):")
    out += [f"  #{t.id} {chain_text(t)}   taught by {_people(t)}" for t in never] or ["  none"]
    return "\n".join(out) + "\n"


def _by_day(triples: Sequence[TripleRecord]) -> str:
    learned = Counter(t.created_at.date().isoformat() for t in triples)
    thanks = Counter(c.at.date().isoformat() for t in triples for c in t.credits
                     if c.part == "confirmation")
    days = sorted(set(learned) | set(thanks))
    return table(["day", "learned", "confirmations"], [[d, learned[d], thanks[d]] for d in days])


def forget(kb: KnowledgeBase, triple_id: int, at: datetime, reason: str = "",
           confirm: Callable[[str], bool] | None = None) -> tuple[bool, str]:
    """Retract a triple after asking (unless `confirm` is None), and say what happened.

    Args:
        kb: the knowledge base.
        triple_id: the triple to retract.
        at: when it is retracted.
        reason: why, kept with the retraction.
        confirm: asks a yes/no question and returns the answer; None means already confirmed.

    Returns:
        (retracted, message).

    Raises:
        KnowledgeError: there is no such triple.
    """
    triple = kb.triple(triple_id)
    if not triple.active:
        return False, f"#{triple_id} was already retracted on {_when(triple.retracted_at)}.\n"  # type: ignore[arg-type]
    question = (f"Forget #{triple.id} {chain_text(triple)} (taught by {_people(triple)}, "
                f"support {triple.support})?")
    if confirm is not None and not confirm(question):
        return False, "Nothing was forgotten.\n"
    kb.retract(triple_id, at, reason or "forgotten on request")
    return True, (f"Forgot #{triple.id} {chain_text(triple)}: it stays in the log as retracted "
                  "and is no longer compiled into rules.\n")
