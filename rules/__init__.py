"""ASP: the knowledge encoding, the compiler of learned triples and the reasoner."""

from rules.compiler import program_text, triple_rules
from rules.reasoner import Reasoner, Reasoning, RuleBook, RuleError, Suggestion
from rules.schema import Situation

__all__ = ["Reasoner", "Reasoning", "RuleBook", "RuleError", "Situation", "Suggestion",
           "program_text", "triple_rules"]
