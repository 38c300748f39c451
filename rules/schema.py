"""The one contract between Python and the ASP encoding: which facts exist and how they are built,
and how the atoms the encoding shows are read back.

Every value goes in as a clingo symbol (`String`, `Number`, `Function`); no text from a person is
ever spliced into program text. Printing a symbol escapes it, so the printed program is the same
program the solver runs. What comes out is read here into plain values, and only read: what it
means (risks, chains, the ranking) the encoding decides.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import clingo.ast
from clingo import Function, Number, String, Symbol

from apprentice.knowledge.records import TripleRecord

ENCODING = Path(__file__).with_name("knowledge.lp")


def encoding_constant(name: str, encoding: Path = ENCODING) -> int:
    """The value of one `#const` of the encoding, read with clingo's own parser."""
    found: list[Symbol] = []

    def keep(statement: clingo.ast.AST) -> None:
        if statement.ast_type == clingo.ast.ASTType.Definition and statement.name == name:
            found.append(statement.value.symbol)

    clingo.ast.parse_files([str(encoding)], keep)
    if not found or found[0].type != clingo.SymbolType.Number:
        raise ValueError(f"{encoding.name} defines no number #const {name}")
    return found[0].number


# How far chains of causes are followed. The encoding's `#const max_depth` is the one place it
# is set; the reasoner's retrieval of relevant triples reads it from there.
MAX_DEPTH = encoding_constant("max_depth")


@dataclass(frozen=True)
class Situation:
    """The instance for one query: what one person said and does, and what holds now.

    Attributes:
        person: who the robot is talking to.
        said: (concept key, positive) for each concept the person stated.
        world: (context, concept key) pairs that hold now ("weather", "rain").
        activities: what the person is doing ("going_out").
        rejected: solution keys the person just turned down.
    """

    person: str
    said: tuple[tuple[str, bool], ...] = ()
    world: tuple[tuple[str, str], ...] = ()
    activities: tuple[str, ...] = ()
    rejected: tuple[str, ...] = ()


def triple_facts(triple: TripleRecord, support: int | None = None) -> list[Symbol]:
    """The facts compiled from one active triple: `leads_to` for a consequence, `comes_from`
    for an origin, then its solution, support, contexts and safety flags.

    `support` stands in for the triple's own: the encoding only compares supports, so a
    program may give them as their rank among its triples (see `Reasoner`).
    """
    t = Number(triple.id)
    # What the cause is to the problem: what it leads to, or where it came from (its origin).
    relation = "comes_from" if triple.origin else "leads_to"
    facts = [Function(relation, [t, String(triple.problem.key), String(triple.cause.key)]),
             Function("support", [t, Number(support or max(triple.support, 1))])]
    if triple.solution is not None:
        facts.append(Function("solves", [t, String(triple.cause.key),
                                         String(triple.solution.key)]))
    facts.extend(Function("in_context", [t, String(tag)]) for tag in triple.contexts)
    # What the safety screen flags (or has not screened yet) is never suggested: the encoding
    # leaves out every triple with such a concept.
    facts.extend(Function("unsafe", [String(c.key)])
                 for c in (triple.problem, triple.cause, triple.solution)
                 if c is not None and c.unsafe)
    return facts


def link_facts(links: Iterable[tuple[int, str, str]]) -> list[Symbol]:
    """Bare chain links (triple id, problem key, cause key), as `leads_to` facts."""
    return [Function("leads_to", [Number(t), String(problem), String(cause)])
            for t, problem, cause in links]


def situation_facts(situation: Situation) -> list[Symbol]:
    """The instance facts of one query."""
    person = String(situation.person)
    facts = [Function("present", [person])]
    facts.extend(Function("said", [person, String(key), Function("pos" if positive else "neg")])
                 for key, positive in situation.said)
    facts.extend(Function("situation", [String(context), String(key)])
                 for context, key in situation.world)
    facts.extend(Function("activity", [person, String(a)]) for a in situation.activities)
    facts.extend(Function("rejected", [person, String(s)]) for s in situation.rejected)
    return facts


@dataclass(frozen=True)
class Exposure:
    """Which situations matter to whom (data/contexts.yaml, handed in by the language floor).

    Attributes:
        by_activity: A context and the activity that exposes a person to it
            (``weather`` → ``going_out``).
        ambient: Contexts that matter to everybody present (``noise``).
    """

    by_activity: tuple[tuple[str, str], ...] = ()
    ambient: tuple[str, ...] = ()


def exposure_facts(exposure: Exposure) -> list[Symbol]:
    """Which situations matter to whom, as static facts."""
    facts = [Function("exposure", [String(c), String(a)]) for c, a in sorted(exposure.by_activity)]
    facts.extend(Function("ambient", [String(c)]) for c in sorted(exposure.ambient))
    return facts


@dataclass(frozen=True)
class ChainAtom:
    """A shown ``chain(Person, T, Depth, Under, How)`` atom: triple T took part in the reasoning
    for a person at a depth, shown under triple ``under`` (None at the top of the chain), as a
    ``link`` of the chain of causes or for its ``cause`` (a risk it answers, a stated cause)."""

    person: str
    triple: int
    depth: int
    under: int | None
    how: str


def chain_atoms(symbols: Iterable[Symbol]) -> list[ChainAtom]:
    """The chain atoms among shown symbols, in the order explanations show them.

    That order is the chain's own tree, depth first: at each level the nearest first, links of
    the chain before triples there for their cause, then the oldest triple.
    """
    atoms = [ChainAtom(s.arguments[0].string, s.arguments[1].number, s.arguments[2].number,
                       s.arguments[3].number or None, s.arguments[4].name)
             for s in symbols if s.match("chain", 5)]
    children: dict[tuple[str, int | None], list[ChainAtom]] = {}
    for atom in sorted(atoms, key=lambda a: (a.depth, a.how != "link", a.triple)):
        children.setdefault((atom.person, atom.under), []).append(atom)
    ordered: list[ChainAtom] = []

    def visit(person: str, under: int | None) -> None:
        for atom in children.get((person, under), []):
            ordered.append(atom)
            visit(person, atom.triple)

    for person in dict.fromkeys(a.person for a in atoms):
        visit(person, None)
    return ordered


@dataclass(frozen=True)
class Answer:
    """The atoms the encoding shows for one query, as Python values.

    Attributes:
        suggested: (person, triple, depth) of each ``suggest`` atom, with the depth of the risk
            its candidate answers.
        unsolved: (person, triple) of each ``unsolved`` atom.
        chain: the ``chain`` atoms, in the order explanations show them (`chain_atoms`).
    """

    suggested: tuple[tuple[str, int, int], ...]
    unsolved: tuple[tuple[str, int], ...]
    chain: tuple[ChainAtom, ...]


def read_answer(symbols: Iterable[Symbol]) -> Answer:
    """Read the shown atoms of an answer set."""
    shown = list(symbols)
    by_name: dict[str, list[list[Symbol]]] = {}  # each symbol's name and arguments read once
    for s in shown:
        by_name.setdefault(s.name, []).append(s.arguments)
    depths = {(a[0].string, a[1].number): a[4].number for a in by_name.get("candidate", ())
              if len(a) == 6}
    suggested = [(a[0].string, a[1].number) for a in by_name.get("suggest", ()) if len(a) == 4]
    return Answer(
        suggested=tuple((person, t, depths[person, t]) for person, t in suggested),
        unsolved=tuple(sorted((a[0].string, a[1].number) for a in by_name.get("unsolved", ())
                              if len(a) == 2)),
        chain=tuple(chain_atoms(shown)) if "chain" in by_name else ())
