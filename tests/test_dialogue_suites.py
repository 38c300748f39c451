"""Every dialogue suite under data/dialogues runs as one pytest test, with the runner's report."""

from __future__ import annotations

from pathlib import Path

import pytest

from apprentice.suite_command import report, run_file
from apprentice.suite_format import find_suites

SUITES = find_suites([str(Path(__file__).resolve().parent.parent / "data" / "dialogues")])


@pytest.mark.parametrize("path", SUITES, ids=[p.stem for p in SUITES])
def test_dialogue_suite(path: Path) -> None:
    result = run_file(str(path))
    if not result.passed:
        pytest.fail(report(result), pytrace=False)
