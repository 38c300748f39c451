"""Files people hand us (suites, scenarios, lexicons, the dialogue, the map, exports): read them
within bounds and check them against one schema each, with one error style.

Every file goes through :func:`read_document` (or :func:`read_json_lines`), which refuses what is
too large, too deep, not UTF-8 or an alias bomb *before* anything expands, and every schema is a
pydantic model (a :class:`Schema`) checked with :func:`validate`, which turns the first problem
into a :class:`DocumentError` naming the file, the key path (``sessions[0].turns[2].say``), what
was expected and a hint. Nothing here raises anything else: a person gets one line, never a
traceback. Each floor passes its own subclass of DocumentError as ``error`` (a suite file raises
``SuiteError``, a scenario ``ScenarioFileError``...), so callers catch what they caught before.

A schema's own checks (a validator) raise :class:`Invalid`, which can say where below the
checked value the problem is, so a check across sessions still names ``sessions[1].day``.
"""

from __future__ import annotations

import difflib
import json
import re
import stat
import types
import typing
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, TypeVar

import yaml
from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, ValidationError

from apprentice.knowledge.errors import DocumentError

__all__ = ["Limits", "DEFAULT_LIMITS", "Schema", "Invalid", "Many", "Regex", "read_document",
           "read_json_lines", "parse_text", "validate", "load", "key_path", "kind_of",
           "QUOTE_HINT"]

T = TypeVar("T")
M = TypeVar("M", bound=BaseModel)

QUOTE_HINT = "quote it: YAML reads a bare yes/no/on/off or a number as another type"

# libyaml where it is installed (it also caps nesting at 1000 levels); the same safe loader
# in pure Python otherwise.
_LOADER: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@dataclass(frozen=True)
class Limits:
    """Bounds on a file people hand us: generous for real files, small for bombs.

    Attributes:
        max_bytes: The largest file read at all.
        max_depth: The deepest nesting of lists and mappings.
        max_values: The most values once YAML aliases are expanded.
    """

    max_bytes: int = 2_000_000
    max_depth: int = 40
    max_values: int = 200_000


DEFAULT_LIMITS = Limits()


class Schema(BaseModel):
    """Base of every file schema: unknown keys are errors, values are not coerced silently."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True, allow_inf_nan=False)


class Invalid(ValueError):
    """A schema's own check failed: why, and where below the value being checked.

    Args:
        why: What is wrong, in words.
        at: Keys and indexes from the checked value down to the culprit.
        hint: What to do about it.
    """

    def __init__(self, why: str, *at: str | int, hint: str | None = None) -> None:
        super().__init__(why)
        self.why, self.at, self.hint = why, at, hint


def _as_tuple(value: Any) -> Any:
    return tuple(value) if isinstance(value, list) else value


Many = Annotated[tuple[T, ...], BeforeValidator(_as_tuple)]
"""A list in the file, an immutable tuple in memory (strict mode takes only real tuples)."""


def _regex(text: str) -> str:
    try:
        re.compile(text)
    except re.error as exc:
        raise Invalid(f"not a valid regular expression: {exc}") from None
    return text


Regex = Annotated[str, AfterValidator(_regex)]
"""A Python regular expression, checked when the file is read rather than when it is used."""


# --- reading ------------------------------------------------------------------------------------

def _read_bytes(path: Path, limits: Limits, error: type[DocumentError]) -> str:
    try:
        if not stat.S_ISREG(path.stat().st_mode):  # a directory, a device, a pipe (would block)
            raise error(str(path), "", "not a regular file")
        with path.open("rb") as stream:
            raw = stream.read(limits.max_bytes + 1)
    except OSError as exc:
        raise error(str(path), "", f"cannot read it: {exc.strerror or exc}") from None
    if len(raw) > limits.max_bytes:
        raise error(str(path), "", f"the file is larger than {limits.max_bytes:,} bytes")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise error(str(path), "", f"not UTF-8 text (byte {exc.start})") from None


def read_document(path: str | Path, limits: Limits = DEFAULT_LIMITS, *,
                  error: type[DocumentError] = DocumentError,
                  json_only: bool | None = None) -> Any:
    """The parsed content of a YAML or JSON file, within ``limits``.

    ``json_only`` reads the file as JSON (None: when its name ends in ``.json``).

    Raises:
        DocumentError: (``error``) If the file cannot be read, is too large, not UTF-8, too
            deep, holds an alias bomb, or does not parse.
    """
    path = Path(path)
    text = _read_bytes(path, limits, error)
    if json_only is None:
        json_only = path.suffix.lower() == ".json"
    return parse_text(text, str(path), json_only=json_only, limits=limits, error=error)


def read_json_lines(path: str | Path, limits: Limits = DEFAULT_LIMITS, *,
                    error: type[DocumentError] = DocumentError) -> list[tuple[int, Any]]:
    """The rows of a JSON Lines file as (line number, value), blank lines left out.

    Raises:
        DocumentError: (``error``) As :func:`read_document`, for the file or any line; the
            file of the error is ``path:line``.
    """
    path = Path(path)
    text = _read_bytes(path, limits, error)
    rows = []
    for number, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            rows.append((number, parse_text(line, f"{path}:{number}", json_only=True,
                                            limits=limits, error=error)))
        except DocumentError as exc:  # the line is in the file name: say only the column
            raise error(exc.file, exc.path.removeprefix("line 1, "), exc.why, exc.hint) \
                from None
    return rows


def parse_text(text: str, file: str, *, json_only: bool = False,
               limits: Limits = DEFAULT_LIMITS,
               error: type[DocumentError] = DocumentError) -> Any:
    """Parse YAML (or only JSON) from ``text`` within ``limits``; see :func:`read_document`.

    A syntax error's key path is where it is (``line 3, column 7``).
    """
    if len(text) > limits.max_bytes:
        raise error(file, "", f"the text is longer than {limits.max_bytes:,} characters")
    try:
        if json_only:
            data = json.loads(text, object_pairs_hook=_unique_keys)
            _check_size(_json_children, (list, dict), data, file, limits, error)
            return data
        return _parse_yaml(text, file, limits, error)
    except RecursionError:
        raise error(file, "", f"nested deeper than {limits.max_depth} levels") from None
    except json.JSONDecodeError as exc:
        raise error(file, f"line {exc.lineno}, column {exc.colno}",
                    f"not valid JSON: {exc.msg}") from None
    except yaml.reader.ReaderError:
        raise error(file, *_control_character(text)) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = exc.problem or exc.context or "does not parse"
        if "maximum nesting depth" in problem:  # libyaml gave up, far below our own limit
            raise error(file, "", f"nested deeper than {limits.max_depth} levels") from None
        raise error(file, where, f"not valid YAML: {problem}") from None
    except yaml.YAMLError as exc:
        raise error(file, "", f"not valid YAML: {_first_line(exc)}") from None
    except _DuplicateKey as exc:
        raise error(file, "", f"the key {exc.args[0]!r} is given twice") from None
    except (ValueError, OverflowError) as exc:  # e.g. a 5000-digit number, the 31st of February
        why = "a number has too many digits" if "digits" in str(exc) else _first_line(exc)
        raise error(file, "", f"a value cannot be read: {why}") from None


class _DuplicateKey(Exception):
    """A JSON object names a key twice (json keeps only the last one, silently)."""


def _unique_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise _DuplicateKey(key)
        out[key] = value
    return out


def _control_character(text: str) -> tuple[str, str]:
    """Where the first character a YAML file must not hold is, and what it is."""
    found = yaml.reader.Reader.NON_PRINTABLE.search(text)
    if found is None:
        return "", "not valid YAML: it holds a character a text file must not hold"
    line = text.count("\n", 0, found.start()) + 1
    column = found.start() - (text.rfind("\n", 0, found.start()) + 1) + 1
    return (f"line {line}, column {column}",
            f"not valid YAML: character #x{ord(found.group()):04x} is not allowed in a text file")


def _first_line(exc: BaseException) -> str:
    return (str(exc).strip().splitlines() or [exc.__class__.__name__])[0]


def _parse_yaml(text: str, file: str, limits: Limits, error: type[DocumentError]) -> Any:
    """Compose the node tree, measure it, and only then build values from it (one parse)."""
    loader = _LOADER(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        _check_size(_yaml_children, (yaml.SequenceNode, yaml.MappingNode), node, file, limits,
                    error)
        _check_keys(node, file, error)
        return loader.construct_document(node)
    finally:
        loader.dispose()


def _yaml_children(node: Any) -> list[Any]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [part for pair in node.value for part in pair]
    return []


def _json_children(value: Any) -> list[Any]:
    if isinstance(value, list):
        return value
    if isinstance(value, dict):
        return list(value.values())
    return []


def _check_size(children: Callable[[Any], list[Any]], containers: tuple[type, ...], root: Any,
                file: str, limits: Limits, error: type[DocumentError]) -> None:
    """Refuse a tree that is too deep, or too large once aliases are expanded.

    Sizes are counted per node and memoised, so a "billion laughs" bomb is measured in time
    linear in its text, before any value is built; a node that contains itself is too deep.
    Only containers are stacked and memoised (a scalar counts 1), so a flat list of millions
    of values costs no more than the list itself.
    """
    size: dict[int, int] = {}
    # (node, depth, None) to measure; (node, depth, its containers) once they are measured.
    stack: list[tuple[Any, int, list[Any] | None]] = [(root, 1, None)]
    while stack:
        node, depth, nested = stack.pop()
        if nested is not None:
            kids = children(node)
            size[id(node)] = 1 + len(kids) - len(nested) + sum(size[id(k)] for k in nested)
            if size[id(node)] > limits.max_values:
                raise error(file, "", f"more than {limits.max_values:,} values once aliases "
                                      "are expanded (refused unexpanded)")
            continue
        if depth > limits.max_depth:
            raise error(file, "", f"nested deeper than {limits.max_depth} levels")
        if id(node) in size:
            continue
        kids = children(node)
        if kids and depth >= limits.max_depth:  # its children, scalars too, are deeper
            raise error(file, "", f"nested deeper than {limits.max_depth} levels")
        nested = [k for k in kids if isinstance(k, containers) and children(k)]
        stack.append((node, depth, nested))
        stack.extend((k, depth + 1, None) for k in nested if id(k) not in size)


def _check_keys(root: Any, file: str, error: type[DocumentError]) -> None:
    """Refuse a mapping that names a key twice: YAML would silently keep only the last one."""
    seen: set[int] = set()
    stack = [root]
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, yaml.MappingNode):
            keys: set[str] = set()
            for key, _ in node.value:
                if isinstance(key, yaml.ScalarNode) and key.value != "<<":
                    if key.value in keys:
                        where = f"line {key.start_mark.line + 1}, column " \
                                f"{key.start_mark.column + 1}"
                        raise error(file, where, f"the key {key.value!r} is given twice")
                    keys.add(key.value)
        stack.extend(_yaml_children(node))


# --- checking -----------------------------------------------------------------------------------

def validate(schema: type[M], data: Any, file: str, hints: dict[str, str] | None = None, *,
             error: type[DocumentError] = DocumentError, prefix: str = "",
             quote_hint: bool = True) -> M:
    """``data`` checked against ``schema``.

    Args:
        schema: The pydantic model of the file.
        data: What :func:`read_document` returned.
        file: The file's name, for the message.
        hints: Extra hints by pydantic error type (e.g. ``{"missing": "..."}``).
        error: The DocumentError subclass to raise.
        prefix: A key path in front of every path (``knowledge[2]`` for part of a file).
        quote_hint: Say "quote it" for a number or boolean where a string belongs (YAML reads
            a bare ``yes`` as a boolean; JSON does not).

    Raises:
        DocumentError: (``error``) For the first problem found, with its key path. An unknown
            key is reported before anything else: it is usually a typo that explains the rest.
    """
    try:
        return schema.model_validate(data)
    except ValidationError as exc:
        found = exc.errors(include_url=False)
        first = next((e for e in found if e["type"] == "extra_forbidden"), found[0])
        loc = list(first["loc"])
        why, hint = _why(first, schema)
        if data is None and not loc:
            why = "the file is empty (expected a mapping)"
        if hint == QUOTE_HINT and not quote_hint:
            hint = None
        cause = (first.get("ctx") or {}).get("error")
        if isinstance(cause, Invalid):
            loc += cause.at
            hint = cause.hint or hint
        path = key_path(loc, data)
        if prefix:
            path = prefix + ("" if not path or path.startswith("[") else ".") + path
        raise error(file, path, why, hint or (hints or {}).get(first["type"])) from None
    except RecursionError:
        raise error(file, prefix, "nested too deeply") from None


def load(schema: type[M], path: str | Path, limits: Limits = DEFAULT_LIMITS, *,
         error: type[DocumentError] = DocumentError, hints: dict[str, str] | None = None) -> M:
    """Read a file within ``limits`` and check it against ``schema`` (one step for both)."""
    json_only = Path(path).suffix.lower() == ".json"
    return validate(schema, read_document(path, limits, error=error, json_only=json_only),
                    str(path), hints, error=error, quote_hint=not json_only)


def key_path(loc: tuple[Any, ...] | list[Any], data: Any = None) -> str:
    """A pydantic location as a key path people read: ``sessions[0].turns[2].say``.

    pydantic puts the names of union members (``str``, ``list[str]``) and validators into
    locations; people never wrote those. With ``data`` (what was validated), a part is kept only
    when it is a key or index of the data there; without it, the names are guessed.
    """
    out = ""
    for part in _plain(loc, data):
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _plain(loc: tuple[Any, ...] | list[Any], data: Any) -> Iterator[Any]:
    if data is None:
        yield from (part for part in loc if not _internal(part))
        return
    here, known = data, True
    for part in loc:
        if known and isinstance(here, dict) and part in here:
            here = here[part]
        elif (known and isinstance(here, list | tuple) and isinstance(part, int)
              and 0 <= part < len(here)):
            here = here[part]
        elif _internal(part):
            continue
        else:  # a missing key, or below a value a validator rewrote: named as it is
            known = False
        yield part


def _internal(part: Any) -> bool:
    """A location part pydantic adds (a union member, a validator), not a key of the file."""
    if not isinstance(part, str):
        return False
    return (part.startswith(("function-", "tagged-union", "literal[", "constrained-"))
            or "[" in part or part in _MEMBER_NAMES)


_MEMBER_NAMES = frozenset({"str", "int", "float", "bool", "none", "list", "dict", "tuple",
                           "is-instance", "lax-or-strict", "json-or-python"})


_TYPES = {bool: "a boolean", int: "a number", float: "a number", str: "a string",
          list: "a list", tuple: "a list", dict: "a mapping", type(None): "nothing (null)"}
_EXPECTED = {"string_type": "a string", "int_type": "a whole number", "bool_type": "true or false",
             "list_type": "a list", "dict_type": "a mapping", "model_type": "a mapping",
             "float_type": "a number", "tuple_type": "a list", "set_type": "a list",
             "frozen_set_type": "a list", "model_attributes_type": "a mapping",
             "none_required": "nothing (null)", "finite_number": "a finite number"}


def kind_of(value: Any) -> str:
    """What a value from a file is, in words (``a boolean``, ``a mapping``...)."""
    return _TYPES.get(type(value), type(value).__name__)


def _why(error: Any, schema: type[BaseModel]) -> tuple[str, str | None]:
    kind, value = error["type"], error.get("input")
    if kind == "missing":
        return "required, but missing", None
    if kind == "extra_forbidden":
        allowed = _fields_at(schema, error["loc"][:-1])
        name = str(error["loc"][-1])
        close = difflib.get_close_matches(name, allowed, n=1, cutoff=0.75)
        return (f"unknown key (allowed: {', '.join(allowed)})" if allowed else "unknown key",
                f"did you mean {close[0]!r}?" if close else None)
    if kind in _EXPECTED:
        hint = QUOTE_HINT if kind == "string_type" and isinstance(value, bool | int | float) \
            else None
        return f"expected {_EXPECTED[kind]}, got {kind_of(value)}", hint
    ctx = error.get("ctx") or {}
    if kind == "string_too_short":
        return ("must not be empty" if ctx.get("min_length") == 1
                else f"shorter than {ctx.get('min_length')} characters"), None
    if kind == "string_too_long":
        return f"longer than {ctx.get('max_length')} characters", None
    if kind in ("too_short", "too_long"):
        bound = ctx.get("min_length") if kind == "too_short" else ctx.get("max_length")
        few = "at least" if kind == "too_short" else "at most"
        return f"expected {few} {bound} item(s), got {ctx.get('actual_length')}", None
    if kind in ("greater_than_equal", "greater_than", "less_than_equal", "less_than"):
        bound = {"greater_than_equal": "at least", "greater_than": "more than",
                 "less_than_equal": "at most", "less_than": "less than"}[kind]
        limit = next(iter(ctx.values()), "?")
        shown = f"{limit:g}" if isinstance(limit, float) else str(limit)
        return f"expected {bound} {shown}, got {value!r}", None
    if kind == "literal_error":
        return f"expected {error['ctx']['expected']}, got {value!r}", None
    cause = ctx.get("error")
    if isinstance(cause, Invalid):
        return cause.why, None
    return str(error.get("msg", kind)).removeprefix("Value error, "), None


def _fields_at(schema: type[BaseModel], loc: tuple[Any, ...]) -> list[str]:
    """The keys the model at ``loc`` allows, following field types down from ``schema``."""
    here: list[Any] = [schema]
    for part in loc:
        below: list[Any] = []
        for kind in here:
            if isinstance(kind, type) and issubclass(kind, BaseModel):
                field = kind.model_fields.get(part) if isinstance(part, str) else None
                below += _members(field.annotation) if field else [kind]
            else:
                for item in _items(kind, part):
                    below += _members(item)
        here = below
    models = [k for k in here if isinstance(k, type) and issubclass(k, BaseModel)]
    return list(models[0].model_fields) if models else []


def _members(kind: Any) -> list[Any]:
    """A type with ``Annotated`` and unions taken apart."""
    if typing.get_origin(kind) is Annotated:
        return _members(typing.get_args(kind)[0])
    if typing.get_origin(kind) in (typing.Union, types.UnionType):
        return [m for arg in typing.get_args(kind) for m in _members(arg)]
    return [kind]


def _items(kind: Any, part: Any) -> list[Any]:
    """The element types of a container type at location part ``part``."""
    args = typing.get_args(kind)
    origin = typing.get_origin(kind)
    if origin in (list, tuple, set, frozenset) and isinstance(part, int):
        return [a for a in args if a is not Ellipsis]
    if origin is dict and args:
        return [args[1]]
    return [kind]  # a union member's name or a validator's: the same type, one level on
