"""Text from people, cleaned once as it enters: utterances and names.

Everything a person types or pipes in passes :func:`clean_utterance` or :func:`clean_name`
before any component sees it, so no NUL, control character, lone surrogate or bidirectional
override reaches the log, the rules, the exports or a terminal, and nothing is unbounded.
"""

from __future__ import annotations

import re
import unicodedata

__all__ = ["MAX_UTTERANCE", "MAX_NAME", "MAX_STORED", "bounded", "clean_utterance",
           "clean_name"]

MAX_UTTERANCE = 2_000  # characters kept of one utterance (the dialogue reads fewer, and says so)
MAX_NAME = 60  # characters of a person's name
MAX_STORED = MAX_UTTERANCE  # characters the knowledge base stores of any one text it logs

# C0/C1 controls (tab and newlines become spaces first), and the format characters that
# reorder or hide text (bidi overrides and isolates, zero-width spaces, BOM).
_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f\u200b\u200e\u200f\u202a-\u202e\u2066-\u2069\ufeff]")
_SURROGATE = re.compile("[\ud800-\udfff]")
_SPACE = re.compile(r"[ \t\r\n\v\f\u2028\u2029]+")


def _clean(text: str, limit: int) -> str:
    # Lone surrogates (from undecodable input) cannot be encoded: make them U+FFFD.
    text = _SURROGATE.sub("\ufffd", text)
    text = unicodedata.normalize("NFC", _SPACE.sub(" ", text))
    text = _CONTROL.sub("", text)
    # Cut at a limit a little past the bound, so callers can still tell that it was long.
    return text.strip()[:limit]


def clean_utterance(text: str, limit: int = MAX_UTTERANCE) -> str:
    """An utterance as the robot reads it: NFC, one line, no control characters, bounded."""
    return _clean(text, limit)


def bounded(text: str, limit: int = MAX_STORED) -> str:
    """Text as the knowledge base stores it: at most `limit` characters, a longer one cut
    with "…" (whichever way it came: the dialogue, an import, a reason given on the command
    line)."""
    return text if len(text) <= limit else text[:limit - 1] + "…"


def clean_name(name: str, limit: int = MAX_NAME) -> str:
    """A person's name as it is stored and said: like an utterance, shorter; never empty."""
    return _clean(name, limit).strip() or "Someone"
