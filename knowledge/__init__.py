"""The knowledge base: people, the conversation log, concepts and problem-cause-solution triples."""

from apprentice.knowledge.db import as_url, default_url
from apprentice.knowledge.records import Concept, Credit, Teaching, TripleRecord
from apprentice.knowledge.store import KnowledgeBase, KnowledgeError

__all__ = ["Concept", "Credit", "KnowledgeBase", "KnowledgeError", "Teaching", "TripleRecord",
           "as_url", "default_url"]
