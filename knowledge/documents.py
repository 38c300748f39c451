"""Files people hand us (suites, scenarios, lexicons, the dialogue, the map, exports): read them
within bounds and check them against one schema each, with one error style.

Every file goes through :func:`read_document`, which refuses what is too large, too deep or an
alias bomb *before* anything expands, and every schema is a pydantic model checked with
:func:`validate`, which turns the first problem into a :class:`DocumentError` naming the file,
the key path (``sessions[0].turns[2].say``), what was expected and a hint. Nothing here raises
anything else: a person gets one line, never a traceback.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

from apprentice.knowledge.errors import DocumentError

__all__ = ["Limits", "Schema", "read_document", "parse_text", "validate", "key_path"]

T = TypeVar("T", bound=BaseModel)


class Limits:
    """Bounds on a file people hand us; generous for real files, small for bombs."""

    def __init__(self, max_bytes: int = 2_000_000, max_depth: int = 40,
                 max_values: int = 200_000) -> None:
        self.max_bytes, self.max_depth, self.max_values = max_bytes, max_depth, max_values


DEFAULT_LIMITS = Limits()


class Schema(BaseModel):
    """Base of every file schema: unknown keys are errors, values are not coerced silently."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


def read_document(path: str | Path, limits: Limits = DEFAULT_LIMITS) -> Any:
    """The parsed content of a YAML or JSON file, within ``limits``.

    Raises:
        DocumentError: If the file cannot be read, is too large or too deep, holds an alias
            bomb, or does not parse.
    """
    path = Path(path)
    try:
        with path.open("rb") as stream:
            raw = stream.read(limits.max_bytes + 1)
    except OSError as error:
        raise DocumentError(str(path), "", f"cannot read it: {error.strerror or error}") from None
    if len(raw) > limits.max_bytes:
        raise DocumentError(str(path), "", f"the file is larger than {limits.max_bytes:,} bytes")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise DocumentError(str(path), "", f"not UTF-8 text (byte {error.start})") from None
    return parse_text(text, str(path), json_only=path.suffix.lower() == ".json", limits=limits)


def parse_text(text: str, file: str, *, json_only: bool = False,
               limits: Limits = DEFAULT_LIMITS) -> Any:
    """Parse YAML (or JSON, a subset of it) from ``text`` within ``limits``; see read_document."""
    if len(text) > limits.max_bytes:
        raise DocumentError(file, "", f"the text is longer than {limits.max_bytes:,} characters")
    try:
        if json_only:
            data = json.loads(text)
            _check_size(_json_children, data, file, limits)
            return data
        node = yaml.compose(text, Loader=yaml.SafeLoader)
        if node is None:
            return None
        _check_size(_yaml_children, node, file, limits)
        return yaml.load(text, Loader=yaml.SafeLoader)  # noqa: S506 - SafeLoader, checked above
    except RecursionError:
        raise DocumentError(file, "", f"nested deeper than {limits.max_depth} levels") from None
    except json.JSONDecodeError as error:
        raise DocumentError(file, "", f"not valid JSON: {error.msg} (line {error.lineno}, "
                                      f"column {error.colno})") from None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        problem = getattr(error, "problem", None) or error.__class__.__name__
        raise DocumentError(file, "", f"not valid YAML: {problem}{where}") from None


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


def _check_size(children: Callable[[Any], list[Any]], root: Any, file: str,
                limits: Limits) -> None:
    """Refuse a tree that is too deep, or too large once aliases are expanded.

    Sizes are counted per node and memoised, so a "billion laughs" bomb is measured in time
    linear in its text, before any value is built.
    """
    size: dict[int, int] = {}
    stack: list[tuple[Any, int, bool]] = [(root, 1, False)]
    while stack:
        node, depth, done = stack.pop()
        if depth > limits.max_depth:
            raise DocumentError(file, "", f"nested deeper than {limits.max_depth} levels")
        if id(node) in size:
            continue
        kids = children(node)
        if done or not kids:
            size[id(node)] = 1 + sum(size.get(id(k), 1) for k in kids)
            if size[id(node)] > limits.max_values:
                raise DocumentError(file, "", f"more than {limits.max_values:,} values once "
                                              "aliases are expanded (refused unexpanded)")
            continue
        stack.append((node, depth, True))
        stack.extend((k, depth + 1, False) for k in kids if id(k) not in size)


def validate(schema: type[T], data: Any, file: str, hints: dict[str, str] | None = None) -> T:
    """``data`` checked against ``schema``.

    Args:
        schema: The pydantic model of the file.
        data: What :func:`read_document` returned.
        file: The file's name, for the message.
        hints: Extra hints by pydantic error type (e.g. ``{"string_type": "quote it"}``).

    Raises:
        DocumentError: For the first problem found, with its key path.
    """
    try:
        return schema.model_validate(data)
    except ValidationError as error:
        first = error.errors(include_url=False)[0]
        raise DocumentError(file, key_path(first["loc"]), _why(first),
                            (hints or {}).get(first["type"])) from None
    except RecursionError:
        raise DocumentError(file, "", "nested too deeply") from None


def key_path(loc: tuple[Any, ...] | list[Any]) -> str:
    """A pydantic location as a key path people read: ``sessions[0].turns[2].say``."""
    out = ""
    for part in _plain(loc):
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _plain(loc: tuple[Any, ...] | list[Any]) -> Iterator[Any]:
    # pydantic adds the names of union members and tagged variants to locations; people never
    # wrote those, so they are left out.
    for part in loc:
        if isinstance(part, str) and (part.startswith(("function-", "tagged-union"))
                                      or "[" in part):
            continue
        yield part


_TYPES = {bool: "a boolean", int: "a number", float: "a number", str: "a string",
          list: "a list", dict: "a mapping", type(None): "nothing (null)"}
_EXPECTED = {"string_type": "a string", "int_type": "a whole number", "bool_type": "true or false",
             "list_type": "a list", "dict_type": "a mapping", "model_type": "a mapping",
             "float_type": "a number", "tuple_type": "a list",
             "model_attributes_type": "a mapping"}


def _why(error: Any) -> str:
    kind, value = error["type"], error.get("input")
    got = _TYPES.get(type(value), type(value).__name__)
    if kind == "missing":
        return "required, but missing"
    if kind == "extra_forbidden":
        return "unknown key"
    if kind in _EXPECTED:
        return f"expected {_EXPECTED[kind]}, got {got}"
    if kind == "literal_error":
        return f"expected {error['ctx']['expected']}, got {value!r}"
    message = str(error.get("msg", kind))
    return message.removeprefix("Value error, ")
