"""Reading files people hand us: bounds before parsing, one schema each, one-line errors."""

from __future__ import annotations

import os
import pickle
import time
from pathlib import Path
from typing import Annotated

import pytest
from pydantic import Field, model_validator

from apprentice.knowledge.documents import (
    QUOTE_HINT,
    Invalid,
    Limits,
    Many,
    Regex,
    Schema,
    key_path,
    parse_text,
    read_document,
    read_json_lines,
    validate,
)
from apprentice.knowledge.entries import KnowledgeEntry, ScenarioKnowledge
from apprentice.knowledge.errors import (
    ApprenticeError,
    DocumentError,
    ExportFileError,
    KnowledgeError,
    ScenarioError,
    ScenarioFileError,
)


class Turn(Schema):
    say: str
    wait: Annotated[float, Field(ge=0)] = 0.0


class Session(Schema):
    speaker: str
    turns: Many[Turn]


class Suite(Schema):
    name: str
    sessions: Many[Session]
    pattern: Regex | None = None
    tags: str | list[str] = ""

    @model_validator(mode="after")
    def _speakers_differ(self) -> Suite:
        names = [s.speaker for s in self.sessions]
        if len(set(names)) < len(names):
            raise Invalid("the same speaker twice", "sessions", len(names) - 1, "speaker")
        return self


def fails(text: str, limits: Limits = Limits()) -> DocumentError:
    with pytest.raises(DocumentError) as caught:
        validate(Suite, parse_text(text, "s.yaml", limits=limits), "s.yaml")
    assert "\n" not in str(caught.value)
    return caught.value


def test_a_valid_document_becomes_the_schema() -> None:
    suite = validate(Suite, parse_text("name: x\nsessions: [{speaker: A, turns: [{say: hi}]}]\n",
                                       "s.yaml"), "s.yaml")
    assert suite.sessions[0].turns == (Turn(say="hi"),)


def test_the_key_path_names_the_culprit_and_the_hint_says_what_to_do() -> None:
    error = fails("name: x\nsessions:\n  - speaker: A\n    turns: [{say: a}, {say: b}, "
                  "{say: yes}]\n")
    assert str(error) == (f"s.yaml: sessions[0].turns[2].say: expected a string, got a boolean "
                          f"({QUOTE_HINT})")
    assert (error.file, error.path, error.hint) == ("s.yaml", "sessions[0].turns[2].say",
                                                    QUOTE_HINT)


@pytest.mark.parametrize(("text", "path", "why"), [
    ("name: x\n", "sessions", "required, but missing"),
    ("name: x\nsessionz: []\n", "sessionz", "unknown key (allowed: name, sessions, pattern, "
                                            "tags)"),
    ("name: x\nsessions: {}\n", "sessions", "expected a list, got a mapping"),
    ("name: x\nsessions: [{speaker: A, turns: [{say: hi, wait: -1}]}]\n",
     "sessions[0].turns[0].wait", "expected at least 0, got -1"),
    ("name: x\nsessions: [{speaker: A, turns: [{say: hi, wait: .inf}]}]\n",
     "sessions[0].turns[0].wait", "expected a finite number, got a number"),
    ("name: x\nsessions: [{speaker: A, turns: []}, {speaker: A, turns: []}]\n",
     "sessions[1].speaker", "the same speaker twice"),
    ("name: x\nsessions: []\npattern: '(unclosed'\n", "pattern",
     "not a valid regular expression: missing ), unterminated subpattern at position 0"),
    ("name: x\nsessions: []\ntags: 3\n", "tags", "expected a string, got a number"),
    ("- a list\n", "", "expected a mapping, got a list"),
    ("", "", "the file is empty (expected a mapping)"),
])
def test_every_problem_is_one_line_with_the_key_path(text: str, path: str, why: str) -> None:
    error = fails(text)
    assert (error.path, error.why) == (path, why)


def test_an_unknown_key_is_reported_first_with_a_guess() -> None:
    # "sessions" is missing too, but the typo explains that.
    error = fails("name: x\nsesions: []\n")
    assert (error.path, error.hint) == ("sesions", "did you mean 'sessions'?")


def test_yaml_that_does_not_parse_names_the_line() -> None:
    error = fails("name: [x\n")
    assert error.path == "line 2, column 1" and error.why.startswith("not valid YAML: ")


def test_a_key_given_twice_is_an_error_not_silently_the_last() -> None:
    assert fails("name: x\nname: y\nsessions: []\n").path == "line 2, column 1"
    with pytest.raises(DocumentError, match="the key 'a' is given twice"):
        parse_text('{"a": 1, "a": 2}', "x.json", json_only=True)


def test_an_alias_bomb_is_refused_fast_before_it_expands() -> None:
    lines = ['a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for level in range(1, 12):  # 9**12 values once expanded
        name, below = chr(ord("a") + level), chr(ord("a") + level - 1)
        lines.append(f"{name}: &{name} [" + ", ".join([f"*{below}"] * 9) + "]")
    started = time.perf_counter()
    error = fails("\n".join(lines))
    assert time.perf_counter() - started < 5
    assert "aliases are expanded" in error.why


def test_a_document_that_contains_itself_is_refused() -> None:
    assert "nested deeper" in fails("&a [*a, *a]").why


@pytest.mark.parametrize("json_only", [False, True])
def test_deep_nesting_is_refused_without_a_recursion_error(json_only: bool) -> None:
    text = "[" * 10_000 + "]" * 10_000
    with pytest.raises(DocumentError, match="nested deeper than 40 levels"):
        parse_text(text, "deep", json_only=json_only)
    assert fails("a: " + "[" * 41 + "]" * 41).why == "nested deeper than 40 levels"
    parse_text("a: " + "[" * 30 + "]" * 30, "deep")  # real files nest a little


def test_a_file_too_large_is_refused_without_reading_it_all(tmp_path: Path) -> None:
    path = tmp_path / "big.yaml"
    path.write_bytes(b"name: " + b"x" * 3_000_000)
    with pytest.raises(DocumentError, match="larger than 2,000,000 bytes"):
        read_document(path)
    assert read_document(path, Limits(max_bytes=4_000_000))["name"].startswith("xxx")


def test_too_many_values_are_refused() -> None:
    with pytest.raises(DocumentError, match="more than 100 values"):
        parse_text("[" + ", ".join(["1"] * 200) + "]", "many", limits=Limits(max_values=100))


@pytest.mark.parametrize("json_only", [False, True])
def test_the_depth_limit_counts_scalars_and_a_flat_list_is_one_level(json_only: bool) -> None:
    limits = Limits(max_depth=3, max_values=10_000)
    parse_text("[[[]], [1, 2], " + ", ".join(["3"] * 5_000) + "]", "flat", json_only=json_only,
               limits=limits)
    with pytest.raises(DocumentError, match="nested deeper than 3 levels"):
        parse_text("[[[[]]]]", "deep", json_only=json_only, limits=limits)
    with pytest.raises(DocumentError, match="nested deeper than 3 levels"):
        parse_text("[[1, [2]]]", "deep", json_only=json_only, limits=limits)
    with pytest.raises(DocumentError, match="more than 10,000 values"):
        parse_text("[[" + ", ".join(["1"] * 10_000) + "]]", "many", json_only=json_only,
                   limits=limits)


def test_escape_codes_in_a_key_are_shown_not_obeyed() -> None:
    error = fails('"\\e]0;owned\\a\\u202e": 1')
    assert error.path == "\\x1b]0;owned\\x07\\u202e"
    assert "\x1b" not in str(error) and "\u202e" not in str(error)


def test_text_that_is_not_utf8_or_has_control_characters(tmp_path: Path) -> None:
    latin = tmp_path / "latin.yaml"
    latin.write_bytes("name: caf\xe9\n".encode("latin-1"))
    with pytest.raises(DocumentError, match=r"latin.yaml: \(top\): not UTF-8 text \(byte 9\)"):
        read_document(latin)
    nul = tmp_path / "nul.yaml"
    nul.write_bytes(b"name: a\x00b\n")
    with pytest.raises(DocumentError, match=r"line 1, column 8: .*character #x0000 is not allowed"):
        read_document(nul)


def test_only_regular_files_are_read(tmp_path: Path) -> None:
    pipe = tmp_path / "pipe.yaml"
    os.mkfifo(pipe)  # opening it would wait for a writer for ever
    for path in (pipe, tmp_path):
        with pytest.raises(DocumentError, match=r"\(top\): not a regular file"):
            read_document(path)


def test_a_missing_file_is_one_line() -> None:
    with pytest.raises(DocumentError, match=r"nowhere.yaml: \(top\): cannot read it: No such file"):
        read_document("nowhere.yaml")


@pytest.mark.parametrize(("text", "why"), [
    ("x: " + "1" * 5000, "a value cannot be read: a number has too many digits"),
    ("x: 2026-02-31", "a value cannot be read: day is out of range for month"),
    ("x: !!python/object/apply:os.system [ls]", "not valid YAML: could not determine a "
                                                 "constructor for the tag"),
])
def test_values_yaml_cannot_build_are_refused(text: str, why: str) -> None:
    with pytest.raises(DocumentError) as caught:
        parse_text(text, "v.yaml")
    assert caught.value.why.startswith(why)


def test_json_is_read_as_json_and_its_errors_name_the_line(tmp_path: Path) -> None:
    path = tmp_path / "x.json"
    path.write_text('{"a": 1,\n "b": }')
    with pytest.raises(DocumentError) as caught:
        read_document(path)
    assert caught.value.path == "line 2, column 7"
    assert caught.value.why.startswith("not valid JSON")


def test_json_lines_are_read_line_by_line(tmp_path: Path) -> None:
    path = tmp_path / "p.jsonl"
    path.write_text('{"a": 1}\n\n{"a": 2}\n')
    assert read_json_lines(path) == [(1, {"a": 1}), (3, {"a": 2})]
    path.write_text('{"a": 1}\n{"a": \n')
    with pytest.raises(DocumentError, match=r"p.jsonl:2: column 7: not valid JSON"):
        read_json_lines(path)


def test_each_floor_raises_its_own_kind_of_document_error() -> None:
    with pytest.raises(ScenarioError):
        parse_text("[", "s.yaml", error=ScenarioFileError)
    with pytest.raises(KnowledgeError):
        validate(Suite, {}, "k.json", error=ExportFileError)
    assert issubclass(ScenarioFileError, DocumentError)
    assert issubclass(DocumentError, ApprenticeError)


def test_a_document_error_survives_pickling() -> None:  # e.g. from a worker process
    error = ScenarioFileError("s.yaml", "people[0].name", "must not be empty", "name them")
    copy = pickle.loads(pickle.dumps(error))
    assert type(copy) is ScenarioFileError and str(copy) == str(error)


def test_a_prefix_puts_a_part_in_its_place() -> None:
    with pytest.raises(DocumentError) as caught:
        validate(Turn, {"say": 1}, "s.yaml", prefix="sessions[0].turns[3]")
    assert caught.value.path == "sessions[0].turns[3].say"


def test_union_member_names_never_reach_the_key_path() -> None:
    assert key_path(("tags", "list[str]", 2), {"tags": ["a", "b", 3]}) == "tags[2]"
    assert key_path(("tags", "str"), {"tags": 3}) == "tags"
    assert key_path(("a", "function-after[f()]", "b")) == "a.b"


def test_knowledge_entries_have_one_shape_everywhere() -> None:
    entry = validate(KnowledgeEntry, {"problem": "rain", "cause": "get wet",
                                      "context": "weather"}, "k.yaml")
    assert entry.context == ("weather",) and entry.taught_by == "suite"  # one tag, not seven
    assert validate(ScenarioKnowledge, {"problem": "rain", "cause": "get wet"},
                    "s.yaml").taught_by == "scenario"
    with pytest.raises(DocumentError, match="context: context is a list of tags"):
        validate(KnowledgeEntry, {"problem": "rain", "cause": "wet",
                                  "context": {"weather": "rain"}}, "k.yaml")
    with pytest.raises(DocumentError, match="cause: must not be empty"):
        validate(KnowledgeEntry, {"problem": "rain", "cause": "  "}, "k.yaml")
    with pytest.raises(DocumentError, match=r"taught_by: .* holds a control character"):
        validate(KnowledgeEntry, {"problem": "rain", "cause": "x", "taught_by": "A\x07"},
                 "k.yaml")
