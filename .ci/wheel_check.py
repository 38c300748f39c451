"""The shipped install, as a user gets it: build the wheel, check it, install it, run it.

1. Builds the wheel from a copy of the working tree (so nothing is written into the checkout and
   no stale build/ folder leaks into it).
2. Checks its contents against pyproject.toml: only ``apprentice/`` and its dist-info, no file
   twice, every module and data file of every floor (``package-dir``) at its mapped place, and
   nothing else; the data the floors read at run time (data/*.yaml, rules/*.lp,
   sim/assets/*.xml, the migrations) among them.
3. Installs it, not editable, into a fresh virtual environment (dependencies from the configured
   package index), and from a folder outside the repository runs the seed conversation piped
   into ``apprentice chat``, Tina's line in a second process, and the shipped rain scenario with
   ``apprentice sim``, checking the exact output and exit codes.

Run with the project's interpreter: ``.venv/bin/python .ci/wheel_check.py`` (``make wheel-check``).
Exit 0 when every check passed, 1 otherwise; one ``ok``/``FAIL`` line per check.
"""

from __future__ import annotations

import fnmatch
import os
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib
import zipfile
from collections import Counter
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
SEED = (("It is so Annoying.", "Robot: Is something bothering you?"),
        ("Yes.", "Robot: So what is the problem?"),
        ("It is freezing.", "Robot: I have no solution for this. I am sorry. I would like to "
                            "understand, why freezing is a problem."),
        ("I will get cold.", "Robot: Is it possible to solve this?"),
        ("Yes.", "Robot: How?"),
        ("By wearing a coat.", "Robot: OK, good to know."))
TINA = ("I am freezing.", "Robot: In order to avoid getting cold, you should wear a coat.")
SKIP = {".git", ".venv", "build", "dist", "__pycache__", ".mypy_cache", ".ruff_cache",
        ".pytest_cache", "out"}

failures: list[str] = []


def check(ok: bool, what: str, detail: str = "") -> None:
    print(f"{'ok  ' if ok else 'FAIL'}  {what}" + (f"\n      {detail}" if detail and not ok
                                                    else ""), flush=True)
    if not ok:
        failures.append(what)


def run(argv: list[str], **options: Any) -> subprocess.CompletedProcess[str]:
    return subprocess.run(argv, capture_output=True, text=True, timeout=1800, **options)


def expected_files(project: dict[str, object]) -> dict[str, Path]:
    """Wheel path -> source file, for every file setuptools should ship."""
    tool = project["tool"]["setuptools"]  # type: ignore[index]
    package_dir: dict[str, str] = tool["package-dir"]
    patterns: list[str] = [p for ps in tool["package-data"].values() for p in ps]
    shipped: dict[str, Path] = {}
    for package in tool["packages"]:
        mapped = max((p for p in package_dir if package == p or package.startswith(p + ".")),
                     key=len)
        folder = REPO / package_dir[mapped] / package[len(mapped):].lstrip(".").replace(".", "/")
        for file in sorted(folder.iterdir()):
            if file.is_file() and (file.suffix == ".py"
                                   or any(fnmatch.fnmatch(file.name, p) for p in patterns)):
                shipped[package.replace(".", "/") + "/" + file.name] = file
    return shipped


def source_files(project: dict[str, object]) -> set[Path]:
    """Every module and data file under the folders the floors map, found by walking them."""
    tool = project["tool"]["setuptools"]  # type: ignore[index]
    patterns = ["*.py"] + [p for ps in tool["package-data"].values() for p in ps]
    found: set[Path] = set()
    for folder in set(tool["package-dir"].values()):
        for root, dirs, files in os.walk(REPO / folder):  # symlinks are not followed
            dirs[:] = [d for d in dirs if d not in SKIP]
            found |= {Path(root) / f for f in files
                      if any(fnmatch.fnmatch(f, p) for p in patterns)}
    return found


def build_wheel(work: Path) -> Path:
    source = work / "source"
    shutil.copytree(REPO, source, symlinks=True,
                    ignore=shutil.ignore_patterns(*SKIP, "*.egg-info", "*.sqlite*"))
    built = run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "-w",
                 str(work / "dist"), str(source)])
    check(built.returncode == 0, "pip wheel --no-deps builds the wheel", built.stderr[-2000:])
    wheels = sorted((work / "dist").glob("apprentice-*.whl"))
    if len(wheels) != 1:
        sys.exit(f"expected one wheel, found {wheels}")
    return wheels[0]


def check_contents(wheel: Path, project: dict[str, object], version: str) -> None:
    names = zipfile.ZipFile(wheel).namelist()
    twice = [n for n, count in Counter(names).items() if count > 1]
    check(not twice, "no file is in the wheel twice", f"twice: {twice}")
    dist_info = f"apprentice-{version}.dist-info"
    tops = sorted({n.split("/")[0] for n in names})
    check(tops == ["apprentice", dist_info], "the wheel adds only apprentice and its dist-info",
          f"top level: {tops}")
    shipped = {n for n in names if n.startswith("apprentice/")}
    expected = expected_files(project)
    missing, extra = sorted(set(expected) - shipped), sorted(shipped - set(expected))
    check(not missing, "every module and data file of the floors is in the wheel",
          f"missing: {missing}")
    check(not extra, "nothing else is in the wheel", f"unexpected: {extra}")
    unlisted = sorted(str(p.relative_to(REPO)) for p in source_files(project) - set(
        expected.values()))
    check(not unlisted, "every source folder is a listed package (pyproject packages)",
          f"not shipped: {unlisted}")
    for pattern in ("apprentice/data/*.yaml", "apprentice/data/scenarios/*.yaml",
                    "apprentice/data/dialogues/*.yaml", "apprentice/data/patterns/*.jsonl",
                    "apprentice/rules/*.lp", "apprentice/rules/mall/*.lp",
                    "apprentice/sim/assets/*.xml", "apprentice/knowledge/migrations/env.py",
                    "apprentice/knowledge/migrations/script.py.mako",
                    "apprentice/knowledge/migrations/versions/*.py"):
        check(bool(fnmatch.filter(shipped, pattern)), f"the wheel ships {pattern}")


def install(wheel: Path, work: Path) -> Path:
    venv = work / "venv"
    made = run([sys.executable, "-m", "venv", str(venv)])
    check(made.returncode == 0, "a fresh virtual environment", made.stderr[-2000:])
    installed = run([str(venv / "bin" / "python"), "-m", "pip", "install", "--quiet",
                     str(wheel)])
    check(installed.returncode == 0, "pip install of the wheel (not editable)",
          installed.stderr[-3000:])
    return venv


def check_installed(venv: Path, work: Path, version: str) -> None:
    outside = work / "elsewhere"  # not the repository: nothing can be imported from the checkout
    outside.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env.update(APPRENTICE_LOG_DIR=str(work / "log"), MUJOCO_GL="egl", PYTHONUNBUFFERED="1")
    env.pop("APPRENTICE_DB", None)
    python, apprentice = str(venv / "bin" / "python"), str(venv / "bin" / "apprentice")

    where = run([python, "-c", "import apprentice, sysconfig; print(apprentice.__file__); "
                 "print(sysconfig.get_paths()['purelib'])"], cwd=outside, env=env)
    lines = where.stdout.split()
    site = Path(lines[1]) if len(lines) == 2 else Path("?")
    check(len(lines) == 2 and Path(lines[0]) == site / "apprentice" / "__init__.py",
          "apprentice is imported from the environment's site-packages",
          where.stdout + where.stderr)
    files = run([python, "-m", "pip", "show", "--files", "apprentice"], cwd=outside, env=env)
    listed = [line.strip() for line in files.stdout.split("Files:", 1)[-1].splitlines()
              if line.strip()]
    strays = [f for f in listed if not (f.startswith(("apprentice/", f"apprentice-{version}."))
                                        or re.fullmatch(r"(\.\./)+bin/apprentice", f))]
    check(bool(listed) and not strays, "installed files: apprentice/, its dist-info and "
          "bin/apprentice", f"strays: {strays}")

    shown = run([apprentice, "--version"], cwd=outside, env=env)
    check(shown.stdout == f"apprentice {version}\n", "apprentice --version",
          shown.stdout + shown.stderr)

    db = work / "knowledge.sqlite"
    max_run = run([apprentice, "chat", "--user", "Max", "--db", str(db)], cwd=outside, env=env,
                  input="".join(f"{said}\n" for said, _ in SEED))
    check(max_run.returncode == 0 and max_run.stdout.splitlines() == [r for _, r in SEED],
          "Max teaches the robot: exactly the seed conversation's lines",
          f"exit {max_run.returncode}\n{max_run.stdout}{max_run.stderr[-2000:]}")
    tina = run([apprentice, "chat", "--user", "Tina", "--db", str(db)], cwd=outside, env=env,
               input=f"{TINA[0]}\n")
    check(tina.returncode == 0 and tina.stdout.splitlines() == [TINA[1]],
          "Tina, in a second process, gets Max's solution",
          f"exit {tina.returncode}\n{tina.stdout}{tina.stderr[-2000:]}")

    scenario = site / "apprentice" / "data" / "scenarios" / "rainy_exit.yaml"
    sim = run([apprentice, "sim", str(scenario)], cwd=outside, env=env)
    check(sim.returncode == 0 and "passed" in sim.stdout,
          f"apprentice sim {scenario.relative_to(site)} passes",
          f"exit {sim.returncode}\n{sim.stdout[-2000:]}{sim.stderr[-2000:]}")


def main() -> int:
    project = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))
    init = (REPO / "apprentice" / "__init__.py").read_text(encoding="utf-8")
    found = re.search(r'^__version__ = "([^"]+)"', init, re.MULTILINE)
    if found is None:
        sys.exit("no __version__ in apprentice/__init__.py")
    version = found.group(1)
    with tempfile.TemporaryDirectory(prefix="apprentice-wheel-") as folder:
        work = Path(folder)
        wheel = build_wheel(work)
        check_contents(wheel, project, version)
        venv = install(wheel, work)
        if not failures:
            check_installed(venv, work, version)
    if failures:
        print(f"wheel check failed: {len(failures)} check(s): " + "; ".join(failures))
        return 1
    print("wheel check: the shipped install works")
    return 0


if __name__ == "__main__":
    sys.exit(main())
