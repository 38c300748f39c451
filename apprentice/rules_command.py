"""`apprentice rules`: print the ASP program, for all knowledge or for one utterance."""

from __future__ import annotations

import argparse
from datetime import datetime

from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.lexicon import context_lexicon
from apprentice.rules.planner import Planner


def print_rules(args: argparse.Namespace) -> int:
    """Print the program; with --say, exactly the program solved for that utterance.

    ``args.db`` is the resolved knowledge base URL.
    """
    kb = KnowledgeBase(args.db)
    try:
        planner = Planner(kb.triples(), context_lexicon().exposure)
    finally:
        kb.close()
    if not args.say:
        print(planner.program(), end="")
        return 0
    from apprentice.nlp.analysis import SemanticAnalyser
    from apprentice.nlp.context import ContextExtractor
    from apprentice.nlp.pipeline import load_pipeline

    nlp = load_pipeline()
    analysis = SemanticAnalyser(nlp).analyse(args.say)
    reading = ContextExtractor(nlp.vocab).extract(analysis)
    for item in args.world:
        key, _, value = item.partition("=")
        planner.world.perceive(key.lower(), value.lower() or None)
    now = datetime.now()
    for context, value in reading.situation:
        planner.world.tell(context, value, now.date())
    said = [(analysis.content.key, True)] if analysis.content else []
    situation = planner.situation(args.user, said, reading.activities, (), now)
    print(planner.program(situation), end="")
    return 0
