"""ASP: the knowledge encoding, the compiler of learned triples and the reasoner."""

from apprentice.rules.compiler import program_text, triple_rules
from apprentice.rules.reasoner import Reasoner, Reasoning, RuleBook, RuleError, Suggestion
from apprentice.rules.schema import Situation

__all__ = ["Reasoner", "Reasoning", "RuleBook", "RuleError", "Situation", "Suggestion",
           "program_text", "triple_rules"]
