"""The docs stay true: the suite format in docs/ names the acts the runner knows, and the README
lists every command of the command tree."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

from apprentice.cli import build_parser
from apprentice.suite_format import FORMAT_ACTS

ROOT = Path(__file__).resolve().parent.parent


def test_the_documented_suite_format_names_exactly_the_runners_acts() -> None:
    text = (ROOT / "docs" / "dialogue-suite-format.md").read_text(encoding="utf-8")
    table = text[text.index("## Dialogue acts"):text.index("## Running")]
    assert set(re.findall(r"^\| `(\w+)` \|", table, re.MULTILINE)) == set(FORMAT_ACTS)


def test_the_readme_lists_every_command() -> None:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    parser = build_parser()
    [commands] = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    for name, sub in commands.choices.items():
        assert f"apprentice {name}" in readme, name
        nested = [a for a in sub._actions if isinstance(a, argparse._SubParsersAction)]
        for group in nested:
            for child in group.choices:
                assert re.search(rf"apprentice {name} [^\n]*\b{child}\b", readme), (name, child)
