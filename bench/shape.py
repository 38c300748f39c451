"""Knowledge in the shape a mall robot's takes after months, for benchmarks.

About one problem per hundred triples; causes shared between problems with a Zipf popularity;
several solutions per cause; chains of causes (a cause that is itself a known problem); 10 %
unsolved; 20 % taught twice, by another person. The everyday concepts of the example
conversations are the most popular ones, so the utterances a benchmark times ("I am
freezing.", "I'm going out." on a rainy day) reach thousands of triples.
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from datetime import datetime, timedelta
from itertools import accumulate

from apprentice.knowledge.records import Concept, Teaching

AT = datetime(2026, 9, 1, 9)
# The head of the popularity curve: what the timed utterances say, and what they lead to.
PROBLEMS = [Concept("freeze", "freeze"), Concept("rain", "rain"),
            Concept("hungry", "hungry", "state"), Concept("tired", "tired", "state")]
CAUSES = [Concept("cold get", "get cold"), Concept("get wet", "get wet"),
          Concept("faint", "faint"), Concept("fall asleep", "fall asleep")]
SOLUTIONS = [Concept("coat wear", "wear a coat"), Concept("take umbrella", "take an umbrella"),
             Concept("eat sandwich", "eat a sandwich"), Concept("bench sit", "sit on a bench")]
CONTEXTS = {"rain": ("weather",), "freeze": ("temperature",)}


def _zipf(rng: random.Random, n: int, s: float = 1.1) -> list[float]:
    weights = [1.0 / (rank ** s) for rank in range(1, n + 1)]
    rng.shuffle(weights[len(PROBLEMS):])  # the head stays the everyday concepts
    return weights


def teachings(size: int, seed: int = 7, people: int = 200) -> Iterator[Teaching]:
    """``size`` triples' worth of teachings (the 20 % taught twice come as extra teachings).

    Args:
        size: How many distinct triples the knowledge base ends with.
        seed: The random seed: the same seed gives the same knowledge.
        people: How many different people teach.
    """
    rng = random.Random(seed)
    n_problems = max(len(PROBLEMS), size // 100)
    n_causes = max(len(CAUSES), size // 30)
    problems = PROBLEMS + [Concept(f"trouble{i} have", f"have trouble{i}")
                           for i in range(n_problems - len(PROBLEMS))]
    causes = CAUSES + [Concept(f"harm{i} suffer", f"suffer harm{i}")
                       for i in range(n_causes - len(CAUSES))]
    # Chains: some causes are themselves problems people complain about.
    causes += rng.sample(problems[len(PROBLEMS):], min(len(problems) - len(PROBLEMS),
                                                       n_causes // 7))
    problem_weights = list(accumulate(_zipf(rng, len(problems))))
    cause_weights = list(accumulate(_zipf(rng, len(causes))))
    seen: set[tuple[str, str, str | None]] = set()
    made = 0
    while made < size:
        problem = rng.choices(problems, cum_weights=problem_weights)[0]
        index = rng.choices(range(len(causes)), cum_weights=cause_weights)[0]
        cause = causes[index]
        if cause.key == problem.key:
            continue
        solution = None
        if rng.random() >= 0.10:  # 10 % unsolved
            pick = rng.randrange(8)  # several solutions per cause
            solution = (SOLUTIONS[index] if index < len(SOLUTIONS) and pick == 0 else
                        Concept(f"remedy{index}x{pick} use", f"use remedy{index}x{pick}"))
        keys = (problem.key, cause.key, solution.key if solution else None)
        if keys in seen:
            continue
        seen.add(keys)
        at = AT + timedelta(minutes=made)
        contexts = CONTEXTS.get(problem.key, ())
        teacher = f"teacher{rng.randrange(people)}"
        yield Teaching(teacher, problem, cause, solution, at, contexts)
        if rng.random() < 0.20:  # taught twice, by someone else
            yield Teaching(f"teacher{rng.randrange(people)}", problem, cause, solution,
                           at + timedelta(days=1), contexts)
        made += 1
