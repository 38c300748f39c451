"""`apprentice test`: run dialogue suites, report what failed, write JUnit, update goldens.

The arguments are in the command tree (`apprentice.cli`); `run_command` runs them and returns 0
only when every suite passed, else 1.
"""

from __future__ import annotations

import argparse
import sys
import time
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any, TextIO

from apprentice.suite_format import SuiteError, find_suites, load_suite
from apprentice.suite_run import SuiteResult, TurnOutcome, run_suite


def run_file(path: str) -> SuiteResult:
    """Load and run one suite file; an invalid file is a failed result, not an exception."""
    started = time.perf_counter()
    try:
        suite = load_suite(Path(path))
    except SuiteError as exc:
        return SuiteResult(path, "(invalid suite)", time.perf_counter() - started,
                           error=f"invalid suite: {exc.path or '(top)'}: {exc.why}")
    try:
        return run_suite(suite)
    except Exception as exc:  # noqa: BLE001 - one broken suite must not stop the others
        return SuiteResult(path, suite.name, time.perf_counter() - started,
                           error=f"the run failed: {exc.__class__.__name__}: {exc}")


def _results(paths: list[str], jobs: int) -> Iterator[SuiteResult]:
    if jobs <= 1 or len(paths) <= 1:
        yield from map(run_file, paths)
        return
    from apprentice.nlp.pipeline import load_pipeline

    # Each worker loads the spaCy pipeline once, then runs many suites.
    with ProcessPoolExecutor(max_workers=jobs, initializer=load_pipeline) as pool:
        yield from pool.map(run_file, paths)


def outcome_report(outcome: TurnOutcome) -> list[str]:
    """The lines about one failed turn."""
    lines = [f"  session {outcome.session} ({outcome.speaker}, day {outcome.day}), "
             f"turn {outcome.turn}: {outcome.say!r}"]
    lines += [f"    ✗ {failure}" for failure in outcome.failures]
    acts = ", ".join(outcome.acts) or "none"
    lines.append(f"    robot replied: {outcome.text!r}  [acts: {acts}]")
    if outcome.concepts:
        lines.append("    using: " + ", ".join(f"{p} {c!r}" for p, c in outcome.concepts))
    return lines


def report(result: SuiteResult) -> str:
    """Everything a person needs to act on a failed suite."""
    lines = [f"{result.file}: {result.name}"]
    if result.error:
        lines.append(f"  {result.error}")
    for outcome in result.outcomes:
        if outcome.failures:
            lines += outcome_report(outcome)
    if result.knowledge_failures:
        lines += [f"  ✗ {failure}" for failure in result.knowledge_failures]
        lines.append("  the knowledge base holds: " + ("; ".join(result.held) or "nothing"))
    return "\n".join(lines)


def write_junit(results: list[SuiteResult], path: str, seconds: float) -> None:
    """One JUnit test case per suite, with the failure report as its text."""
    failed = sum(not r.passed for r in results)
    root = ET.Element("testsuites", tests=str(len(results)), failures=str(failed),
                      time=f"{seconds:.3f}")
    suite = ET.SubElement(root, "testsuite", name="apprentice dialogue suites",
                          tests=str(len(results)), failures=str(failed), errors="0",
                          time=f"{seconds:.3f}")
    for result in results:
        case = ET.SubElement(suite, "testcase", classname=Path(result.file).stem,
                             name=f"{result.file}: {result.name}", time=f"{result.seconds:.3f}")
        if not result.passed:
            first = result.error or next(
                (f for o in result.outcomes for f in o.failures),
                result.knowledge_failures[0] if result.knowledge_failures else "failed")
            failure = ET.SubElement(case, "failure", message=first)
            failure.text = report(result)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)


def run_command(args: argparse.Namespace, out: TextIO = sys.stdout) -> int:
    """Run the suites named on the command line; 0 only when all pass."""
    paths = [str(p) for p in find_suites(args.paths)]
    missing = [p for p in paths if not Path(p).is_file()]
    if not paths:
        print("no suites found (looked for *.yaml / *.yml)", file=out)
    started = time.perf_counter()
    results: list[SuiteResult] = []
    for result in _results([p for p in paths if p not in missing], args.jobs):
        results.append(result)
        status = "PASS" if result.passed else "FAIL"
        print(f"{status}  {result.file}  ({result.turns} turns, {result.seconds:.2f} s)",
              file=out, flush=True)
        if not result.passed:
            print(report(result), file=out, flush=True)
        if args.update and result.error is None:
            print(f"      {update_suite(result)}", file=out)
    for path in missing:
        results.append(SuiteResult(path, "(missing)", 0.0, error="no such file"))
        print(f"FAIL  {path}  (no such file)", file=out)
    seconds = time.perf_counter() - started
    turns = sum(r.turns for r in results)
    rate = turns / seconds if seconds > 0 else 0.0
    print(f"ran {len(results)} suites, {turns} turns in {seconds:.1f} s ({rate:.0f} turns/s)",
          file=out)
    if args.junit_xml:
        write_junit(results, args.junit_xml, seconds)
    failed = sum(not r.passed for r in results)
    print(f"{len(results) - failed} passed, {failed} failed", file=out, flush=True)
    return 0 if failed == 0 and results else 1


def update_suite(result: SuiteResult) -> str:
    """Rewrite the golden expectations of a suite file from a run, keeping its comments."""
    from ruamel.yaml import YAML

    yaml = YAML()  # round-trip mode keeps comments, order and quoting
    yaml.preserve_quotes = True
    yaml.width = 100
    path = Path(result.file)
    doc: Any = yaml.load(path.read_text(encoding="utf-8"))
    by_turn = {(o.session, o.turn): o for o in result.outcomes}
    changed = 0
    for s_index, session in enumerate(doc["sessions"], 1):
        for t_index, turn in enumerate(session["turns"], 1):
            expect, outcome = turn.get("expect"), by_turn.get((s_index, t_index))
            if expect is None or outcome is None:
                continue
            changed += _update_expect(expect, outcome)
    with path.open("w", encoding="utf-8") as stream:
        yaml.dump(doc, stream)
    return f"updated {changed} expectation(s) in {path}"


def _update_expect(expect: Any, outcome: TurnOutcome) -> int:
    golden: dict[str, Any] = {
        "act": list(outcome.acts) if len(outcome.acts) != 1 else outcome.acts[0],
        "text": outcome.text, "silent": not outcome.text}
    golden.update(dict(outcome.concepts))
    changed = 0
    for key in ("act", "text", "silent", "problem", "cause", "solution"):
        if key in expect and key in golden and expect[key] != golden[key]:
            expect[key] = golden[key]
            changed += 1
    return changed
