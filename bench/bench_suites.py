"""Throughput of the dialogue-suite runner on our own suite library (data/dialogues).

Runs every suite through the real system in-process, exactly as `apprentice test` does (each
suite on a fresh SQLite knowledge base, all actors, spaCy, clingo), once with one process and
once with two worker processes, and prints wall time, suites, turns and turns per second.

    .venv/bin/python bench/bench_suites.py [--jobs 1 2] [PATH ...]

The spaCy pipeline is loaded once before timing the one-process run (its load time is printed
separately); the parallel run includes starting the workers, each of which loads it once.
"""

from __future__ import annotations

import argparse
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from apprentice.nlp.pipeline import load_pipeline  # noqa: E402
from apprentice.suite_command import run_file  # noqa: E402
from apprentice.suite_format import find_suites  # noqa: E402
from apprentice.suite_run import SuiteResult  # noqa: E402


def run_all(paths: list[str], jobs: int) -> tuple[float, list[SuiteResult]]:
    """Run every suite with `jobs` processes; returns (wall seconds, results)."""
    started = time.perf_counter()
    if jobs <= 1:
        results = [run_file(p) for p in paths]
    else:
        with ProcessPoolExecutor(max_workers=jobs, initializer=load_pipeline) as pool:
            results = list(pool.map(run_file, paths))
    return time.perf_counter() - started, results


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="*", default=[str(ROOT / "data" / "dialogues")])
    parser.add_argument("--jobs", type=int, nargs="+", default=[1, 2])
    args = parser.parse_args()
    paths = [str(p) for p in find_suites(args.paths)]
    started = time.perf_counter()
    load_pipeline()
    print(f"spaCy pipeline loaded in {time.perf_counter() - started:.2f} s; "
          f"{len(paths)} suites")
    print(f"{'jobs':>4}  {'wall s':>7}  {'suites':>6}  {'turns':>5}  {'turns/s':>7}  "
          f"{'passed':>6}  {'slowest suite':<30}")
    failed_any = False
    for jobs in args.jobs:
        seconds, results = run_all(paths, jobs)
        turns = sum(r.turns for r in results)
        passed = sum(r.passed for r in results)
        failed_any |= passed != len(results)
        slowest = max(results, key=lambda r: r.seconds)
        print(f"{jobs:>4}  {seconds:>7.2f}  {len(results):>6}  {turns:>5}  "
              f"{turns / seconds:>7.1f}  {passed:>6}  "
              f"{Path(slowest.file).name} ({slowest.seconds:.2f} s)")
    return 1 if failed_any else 0


if __name__ == "__main__":
    raise SystemExit(main())
