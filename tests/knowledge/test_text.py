"""Text from people is cleaned once at the boundary: NFC, no controls, surrogates or overrides."""

from __future__ import annotations

import unicodedata

from apprentice.knowledge.text import MAX_NAME, MAX_UTTERANCE, clean_name, clean_utterance


def test_controls_nul_and_overrides_are_removed_and_lines_joined() -> None:
    assert clean_utterance("It\x00 is\tfree\u202ezing\x1b[31m!\r\nReally") == (
        "It is freezing[31m! Really")


def test_a_lone_surrogate_becomes_the_replacement_character() -> None:
    cleaned = clean_utterance("caf\udce9 time")
    assert cleaned == "caf\ufffd time"
    cleaned.encode("utf-8")  # encodable: the log and the exports can hold it


def test_text_is_nfc_and_bounded() -> None:
    decomposed = "cafe\u0301"
    assert clean_utterance(decomposed) == unicodedata.normalize("NFC", decomposed)
    assert len(clean_utterance("a" * 100_000)) == MAX_UTTERANCE


def test_names_are_bounded_and_never_empty() -> None:
    assert clean_name(" \x00\u200b ") == "Someone"
    assert clean_name("  Max  ") == "Max"
    assert len(clean_name("X" * 500)) == MAX_NAME
