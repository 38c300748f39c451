"""The command tree as a person meets it: help at once, one error style, exit codes, Ctrl-C, logs.

Real processes where it matters (imports, terminals, signals), `main(argv)` in-process elsewhere.
"""

from __future__ import annotations

import argparse
import logging
import os
import pty
import re
import signal
import subprocess
import sys
from collections.abc import Iterator
from datetime import datetime
from pathlib import Path

import platformdirs
import pytest

import apprentice
from apprentice import cli, settings
from apprentice.knowledge.records import Concept, Teaching
from apprentice.knowledge.store import KnowledgeBase
from apprentice.progress import Progress, Status

APPRENTICE = [sys.executable, "-m", "apprentice"]
HEAVY = ("spacy", "clingo", "mujoco", "sqlalchemy", "alembic", "networkx", "matplotlib")
SCENARIOS = Path(__file__).resolve().parent.parent / "data" / "scenarios"


def env(**extra: str) -> dict[str, str]:
    return {**os.environ, "PYTHONUNBUFFERED": "1", **extra}


def heavy_in(modules: list[str]) -> list[str]:
    return sorted({m.split(".")[0] for m in modules} & set(HEAVY))


def test_help_imports_none_of_the_heavy_libraries() -> None:
    run = subprocess.run([sys.executable, "-X", "importtime", *APPRENTICE[1:], "--help"],
                         capture_output=True, text=True, timeout=60, env=env())
    assert run.returncode == 0
    assert "kb" in run.stdout and "sim" in run.stdout
    imported = re.findall(r"^import time:\s+\d+ \|\s+\d+ \|\s*(\S+)$", run.stderr, re.MULTILINE)
    assert "apprentice.cli" in imported  # the measurement itself worked
    assert heavy_in(imported) == []


def test_every_subcommands_help_is_built_without_importing_a_floor() -> None:
    script = """
import sys
from apprentice.cli import main
for argv in (["chat"], ["rules"], ["test"], ["graph"], ["kb"], ["sim"],
             *(["kb", name] for name in ("list", "show", "why", "stats", "words", "forget",
                                          "export", "import", "erase-person", "prune-log"))):
    assert main([*argv, "--help"]) == 0, argv
print(" ".join(sorted(sys.modules)))
"""
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=60, env=env())
    assert run.returncode == 0, run.stderr
    modules = run.stdout.splitlines()[-1].split()
    assert heavy_in(modules) == []
    assert not [m for m in modules if m.startswith(("apprentice.knowledge", "apprentice.nlp",
                                                     "apprentice.actors", "apprentice.sim"))]


def test_version_from_the_package(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["--version"]) == 0
    assert capsys.readouterr().out == f"apprentice {apprentice.__version__}\n"
    run = subprocess.run([*APPRENTICE, "--version"], capture_output=True, text=True,
                         timeout=60, env=env())
    assert (run.returncode, run.stdout) == (0, f"apprentice {apprentice.__version__}\n")


@pytest.mark.parametrize(("argv", "message"), [
    (["kb", "show", "seven"], "apprentice: kb show: argument id: invalid int value: 'seven'"),
    (["chta"], "apprentice: argument COMMAND: invalid choice: 'chta'"),
    (["kb"], "apprentice: kb: the following arguments are required: COMMAND"),
    (["sim"], "apprentice: sim: the following arguments are required: scenario"),
    (["graph", "--format", "jpeg"], "apprentice: graph: argument --format: invalid choice"),
])
def test_usage_errors_are_one_line_and_exit_2(argv: list[str], message: str,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith(message)
    assert err.count("\n") == 1


def test_no_command_shows_the_commands_and_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main([]) == 2
    err = capsys.readouterr().err
    assert "chat" in err and "kb" in err and "sim" in err


def test_verbose_may_follow_the_subcommand() -> None:
    parser = cli.build_parser()
    assert parser.parse_args(["kb", "list", "-v"]).verbose is True
    assert parser.parse_args(["-v", "kb", "list"]).verbose is True
    assert parser.parse_args(["kb", "list"]).verbose is False


def test_the_parsers_graph_formats_are_the_renderers() -> None:
    from apprentice.presentation.formats import FORMATS

    assert cli.GRAPH_FORMATS == FORMATS


def on_a_terminal(argv: list[str], stream: str, until: bytes | None = None,
                  then: signal.Signals | None = None,
                  **options: str) -> tuple[int, bytes, str]:
    """Run `apprentice` with stdout or stderr on a pseudo-terminal, the other one piped.

    Reads the terminal until `until` appears, then sends `then`; returns the exit code, all
    the terminal showed, and the piped stream.
    """
    leader, follower = pty.openpty()
    tty = {stream: follower}
    piped = "stderr" if stream == "stdout" else "stdout"
    process = subprocess.Popen([*APPRENTICE, *argv], stdin=subprocess.PIPE,
                               **{piped: subprocess.PIPE}, **tty, env=env(**options))
    os.close(follower)
    shown = b""
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:  # the process closed the terminal: it has ended
            break
        if not chunk:
            break
        shown += chunk
        if until is not None and then is not None and until in shown:
            process.send_signal(then)
            until = None
    out, err = process.communicate(timeout=120)
    os.close(leader)
    return process.returncode, shown, (out if piped == "stdout" else err).decode()


def test_a_binary_graph_to_a_terminal_is_a_usage_error(kb: KnowledgeBase) -> None:
    code, _shown, err = on_a_terminal(["graph", "--format", "png", "--db", kb.url], "stdout")
    assert code == 2
    assert err == "apprentice: --format png needs --out FILE (or a pipe)\n"


def test_ctrl_c_while_the_language_model_loads_exits_130_quietly(db_path: str) -> None:
    code, shown, out = on_a_terminal(["chat", "--db", db_path], "stderr",
                                     until=cli.LOADING.encode(), then=signal.SIGINT)
    assert code == 130
    assert out == ""
    assert shown.decode().replace("\r\x1b[K", "") == cli.LOADING  # said, erased, nothing else


def test_ctrl_c_at_the_chat_prompt_exits_130_quietly(db_path: str) -> None:
    process = subprocess.Popen([*APPRENTICE, "chat", "--user", "Max", "--db", db_path],
                               stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, env=env())
    assert process.stderr is not None
    banner = process.stderr.readline()  # the mind runs and reads the next line
    assert banner.startswith("Apprentice: knowledge base")
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=120)
    assert (process.returncode, out, err) == (130, "", "")


def test_a_knowledge_error_is_one_line_and_its_traceback_is_logged(tmp_path: Path) -> None:
    missing = tmp_path / "typo.sqlite"
    logs = tmp_path / "logs"
    run = subprocess.run([*APPRENTICE, "kb", "why", "I am freezing", "--db", str(missing)],
                         capture_output=True, text=True, timeout=120,
                         env=env(APPRENTICE_LOG_DIR=str(logs)))
    assert run.returncode == 1
    # Piped, the language model loads without a word: the one line is all there is.
    assert run.stderr == f"apprentice: there is no knowledge base at {missing}\n"
    assert run.stdout == ""
    logged = (logs / "apprentice.log").read_text()
    assert "Traceback" in logged and "KnowledgeError: there is no knowledge base" in logged


def test_an_unexpected_exception_is_an_internal_error_with_the_log_named(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch,
        restore_logging: None) -> None:
    monkeypatch.setenv("APPRENTICE_LOG_DIR", str(tmp_path))
    log_file = settings.setup_logging(verbose=False)
    # A command whose run function fails the way a bug does: json.loads given the arguments.
    args = argparse.Namespace(command="graph", run="json:loads", language=lambda _a: False)
    assert cli.run_command(args, log_file) == 1
    err = capsys.readouterr().err
    assert err == ("apprentice: internal error: TypeError: the JSON object must be str, bytes "
                   f"or bytearray, not Namespace (details in {tmp_path / 'apprentice.log'})\n")
    assert "Traceback" in (tmp_path / "apprentice.log").read_text()


@pytest.mark.parametrize("argv", [["sim"], ["chat", "--sim"]])
def test_a_scenario_that_cannot_be_read_is_one_line_and_exit_1(
        argv: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main([*argv, str(tmp_path / "typo.yaml")]) == 1
    err = capsys.readouterr().err
    assert err.startswith("apprentice: ") and "typo.yaml" in err
    assert err.count("\n") == 1


def test_the_viewer_without_a_display_is_a_usage_error(
        capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    assert cli.main(["sim", str(SCENARIOS / "sunny_exit.yaml"), "--viewer"]) == 2
    assert capsys.readouterr().err == "apprentice: --viewer needs a display (DISPLAY is not set)\n"


def test_a_closed_pipe_ends_quietly(kb: KnowledgeBase) -> None:
    process = subprocess.Popen([*APPRENTICE, "kb", "list", "--db", kb.url],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env())
    assert process.stdout is not None
    process.stdout.close()  # like `| head -0`: nobody reads what it prints
    _out, err = process.communicate(timeout=120)
    assert (process.returncode, err) == (1, b"")


def test_db_option_then_environment_then_default(tmp_path: Path,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    given, from_env = tmp_path / "given.sqlite", tmp_path / "env.sqlite"
    monkeypatch.delenv("APPRENTICE_DB", raising=False)
    assert settings.resolve_db(None, temporary=True) is None
    assert settings.resolve_db(None).endswith("/apprentice/knowledge.sqlite")  # type: ignore[union-attr]
    monkeypatch.setenv("APPRENTICE_DB", str(from_env))
    assert settings.resolve_db(None) == f"sqlite:///{from_env}"
    assert settings.resolve_db(None, temporary=True) == f"sqlite:///{from_env}"
    assert settings.resolve_db(str(given)) == f"sqlite:///{given}"
    assert settings.resolve_db("sqlite://") == "sqlite://"


def test_sim_and_rules_use_the_knowledge_base_of_the_environment(
        tmp_path: Path, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    db = tmp_path / "shared.sqlite"
    monkeypatch.setenv("APPRENTICE_DB", str(db))
    assert cli.main(["sim", str(SCENARIOS / "sunny_exit.yaml")]) == 0
    assert "knowledge base after the run: 1 triple(s)" in capsys.readouterr().out
    assert cli.main(["rules"]) == 0
    assert 'solves(1,"get wet","take umbrella").' in capsys.readouterr().out.splitlines()


@pytest.fixture
def restore_logging() -> Iterator[None]:
    root = logging.getLogger()
    handlers, level = root.handlers[:], root.level
    yield
    for handler in root.handlers:
        if handler not in handlers:
            handler.close()
    root.handlers[:], root.level = handlers, level


def test_the_log_rotates_in_the_folder_the_environment_names(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, restore_logging: None) -> None:
    monkeypatch.setenv("APPRENTICE_LOG_DIR", str(tmp_path / "logs"))
    path = settings.setup_logging(verbose=False)
    assert path == tmp_path / "logs" / "apprentice.log"
    line = "x" * 1000
    for _ in range(2500):  # 2.5 MB: two rollovers
        logging.getLogger("apprentice.test").warning(line)
    names = sorted(p.name for p in path.parent.iterdir())
    assert names == ["apprentice.log", "apprentice.log.1", "apprentice.log.2"]
    assert all(p.stat().st_size <= settings.LOG_BYTES for p in path.parent.iterdir())


def test_tests_never_log_into_the_users_folder() -> None:
    assert settings.log_dir() != Path(platformdirs.user_log_dir("apprentice"))
    assert settings.log_dir().is_dir()


def _read_all(leader: int) -> str:
    """Everything written to a pty whose other end is closed: one read may return only the
    first writes."""
    shown = b""
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:  # the other end is closed and drained
            break
        if not chunk:
            break
        shown += chunk
    os.close(leader)
    return shown.decode()


def test_progress_is_shown_on_a_terminal_and_erased() -> None:
    leader, follower = pty.openpty()
    with os.fdopen(follower, "w", encoding="utf-8") as stream:
        with Progress("Importing", 3, stream) as progress:
            progress(1)
            progress(3)
    shown = _read_all(leader)
    steps = [s for s in shown.split("\r\x1b[K") if s]
    assert steps == ["Importing: 0 of 3", "Importing: 1 of 3", "Importing: 3 of 3"]
    assert shown.endswith("\r\x1b[K")


def test_progress_says_nothing_when_piped(tmp_path: Path) -> None:
    with (tmp_path / "piped.txt").open("w") as stream:
        with Status("Loading the language model…", stream), Progress("Importing", 2, stream) as p:
            p(1)
    assert (tmp_path / "piped.txt").read_text() == ""


def test_kb_import_counts_on_a_terminal_and_is_quiet_when_piped(tmp_path: Path) -> None:
    source = tmp_path / "source.sqlite"
    kb = KnowledgeBase(str(source))
    kb.teach_many(Teaching("Max", Concept(f"trouble{i} have", f"have trouble{i}"),
                           Concept("cold get", "get cold"), Concept("coat wear", "wear a coat"),
                           datetime(2026, 12, 14, 9)) for i in range(40))
    kb.close()
    export = tmp_path / "known.json"
    assert cli.main(["kb", "export", str(export), "--db", str(source)]) == 0
    code, shown, out = on_a_terminal(["kb", "import", str(export), "--db",
                                      str(tmp_path / "a.sqlite")], "stderr")
    assert code == 0 and "imported" in out
    assert f"Importing {export}: 40 of 40".encode() in shown
    piped = subprocess.run([*APPRENTICE, "kb", "import", str(export), "--db",
                            str(tmp_path / "b.sqlite")], capture_output=True, text=True,
                           env=env(), timeout=120)
    assert piped.returncode == 0 and piped.stderr == ""
