"""The suite runner against the contract: reports, exit codes, invalid files, JUnit, --update."""

from __future__ import annotations

import argparse
import io
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from apprentice.suite_command import run_command
from apprentice.suite_format import SuiteError, parse_suite

EXAMPLE = Path(__file__).resolve().parent.parent / "data/dialogues/example_max_and_tina.yaml"


def run(*paths: Path, junit: Path | None = None, update: bool = False) -> tuple[int, str]:
    out = io.StringIO()
    args = argparse.Namespace(paths=[str(p) for p in paths], junit_xml=str(junit) if junit
                              else None, jobs=1, update=update)
    return run_command(args, out), out.getvalue()


def test_the_format_example_passes_and_prints_the_closing_line() -> None:
    code, out = run(EXAMPLE)
    assert code == 0
    assert out.splitlines()[-1] == "1 passed, 0 failed"


def test_a_broken_expectation_names_turn_check_and_reply(tmp_path: Path) -> None:
    broken = tmp_path / "broken.yaml"
    broken.write_text(EXAMPLE.read_text().replace("expect: {act: ask_solvable}",
                                                  "expect: {act: ask_solution}"))
    code, out = run(broken, EXAMPLE, junit=tmp_path / "report.xml")
    assert code == 1
    assert "session 1 (Max, day 1), turn 4: 'I will get cold.'" in out
    assert "act: expected ask_solution, got ask_solvable" in out
    assert "robot replied: 'Is it possible to solve this?'" in out
    assert out.splitlines()[-1] == "1 passed, 1 failed"
    cases = ET.parse(tmp_path / "report.xml").getroot().iter("testcase")
    assert [c.find("failure") is not None for c in cases] == [True, False]


def test_knowledge_checks_report_what_is_held(tmp_path: Path) -> None:
    wrong = tmp_path / "wrong.yaml"
    wrong.write_text(EXAMPLE.read_text().replace(
        "- {problem: freezing, cause: get cold, solution: wear a coat}",
        "- {problem: freezing, solution: wear a hat}\n"
        "expect_no_knowledge:\n  - {cause: getting cold}"))
    code, out = run(wrong)
    assert code == 1
    assert "expected knowledge {problem: freezing, solution: wear a hat}" in out
    assert "must not be in the knowledge base" in out
    assert "the knowledge base holds: #1" in out


@pytest.mark.parametrize(("fact", "held"), [
    ("{problem: freezing, cause: get cold, solution: wear a coat}", True),
    ("{problem: it is freezing, cause: getting cold, solution: wear a warm coat}", True),
    ("{solution: wear a coat when you go out}", True),   # says a little more
    ("{cause: not get cold}", False),                    # the other polarity
    ("{solution: wear a hat}", False),                   # another solution
    ("{solution: wear a coat, a hat, gloves and a scarf}", False),  # far more than was taught
    ("{problem: coat}", False),
])
def test_expected_knowledge_is_met_by_what_names_it(tmp_path: Path, fact: str,
                                                      held: bool) -> None:
    suite = tmp_path / "named.yaml"
    suite.write_text(EXAMPLE.read_text().replace(
        "- {problem: freezing, cause: get cold, solution: wear a coat}", f"- {fact}"))
    code, out = run(suite)
    assert (code == 0) == held, out


@pytest.mark.parametrize(("text", "path"), [
    ("name: x\nsessions:\n  - speaker: A\n    turns:\n      - say: yes\n", "sessions[0].turns[0].say"),
    ("name: x\nsessions:\n  - speaker: A\n    turns:\n      - expect: {act: chat}\n",
     "sessions[0].turns[0].say"),
    ("name: x\nsessions: []\nextra: 1\n", "extra"),
    ("name: x\nsessions:\n  - speaker: A\n    turns:\n      - say: hi\n        expect: {acts: chat}\n",
     "sessions[0].turns[0].expect.acts"),
    ("name: x\nsessions:\n  - {speaker: A, day: 2, turns: []}\n  - {speaker: B, day: 1, turns: []}\n",
     "sessions[1].day"),
    ("name: x\nsessions:\n  - speaker: A\n    turns:\n      - say: hi\n        expect: {act: sugest}\n",
     "sessions[0].turns[0].expect.act"),
    ("name: [x\n", "line 2, column 1"),
])
def test_invalid_suites_name_the_key_path(text: str, path: str) -> None:
    with pytest.raises(SuiteError) as error:
        parse_suite(text, "s.yaml")
    assert error.value.path == path


def test_the_acts_of_the_format_are_known_names() -> None:
    suite = parse_suite("name: x\nsessions:\n  - speaker: A\n    turns:\n      - say: hi\n"
                        "        expect: {act: [check_meaning, decline], not_act: apologize}\n",
                        "s.yaml")
    expect = suite.sessions[0].turns[0].expect
    assert expect is not None and expect.act == ("check_meaning", "decline")


def test_an_invalid_suite_fails_and_the_others_still_run(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nsessionz: []\n")
    code, out = run(bad, EXAMPLE)
    assert code == 1 and "sessionz: unknown key" in out
    assert out.splitlines()[-1] == "1 passed, 1 failed"


def test_update_rewrites_goldens_and_keeps_comments(tmp_path: Path) -> None:
    suite = tmp_path / "golden.yaml"
    suite.write_text(textwrap.dedent("""\
        # my comment stays
        name: golden
        sessions:
          - speaker: Max
            turns:
              - say: It is so annoying.
                expect: {act: chat, text: "old text"}  # and this one
        """))
    assert run(suite)[0] == 1
    code, out = run(suite, update=True)
    assert "updated 2 expectation(s)" in out
    text = suite.read_text()
    assert "# my comment stays" in text and "# and this one" in text
    assert run(suite)[0] == 0


def test_pre_taught_knowledge_and_world(tmp_path: Path) -> None:
    suite = tmp_path / "rain.yaml"
    suite.write_text(textwrap.dedent("""\
        name: pre-taught rain
        knowledge:
          - {problem: raining, cause: get wet, solution: take an umbrella, context: [weather]}
        world: {weather: rain}
        sessions:
          - speaker: Tina
            turns:
              - say: I'm heading out now.
                expect: {act: suggest, solution: take an umbrella, cause: getting wet}
          - speaker: Tom
            day: 2
            world: {weather: sun}
            turns:
              - say: I'm heading out now.
                expect: {not_act: suggest}
        """))
    code, out = run(suite)
    assert code == 0, out
