"""What people taught, made safe for every output format before it is written.

Text reaches the knowledge base from conversations (cleaned as it enters), but also from
imports and older knowledge bases. Each format is strict in its own way: XML 1.0 (GraphML, GEXF,
SVG) forbids most control characters, a terminal obeys escape codes, and no encoder takes a lone
surrogate. So the graph is cleaned once before any format sees it, and text for a terminal is
made printable.
"""

from __future__ import annotations

import re

import networkx as nx

__all__ = ["clean", "clean_graph", "printable"]

# Not allowed in XML 1.0, unprintable, or unencodable: C0 controls but tab and newline, DEL,
# C1 controls, lone surrogates, and the two non-characters XML excludes.
_UNSAFE = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\ud800-\udfff\ufffe\uffff]")
_CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\ud800-\udfff]")


def clean(text: str) -> str:
    """``text`` with every character no output format can hold replaced by U+FFFD."""
    return _UNSAFE.sub("\ufffd", text)


# Ids are also XML attributes, where a reader turns tabs and newlines into spaces: an id with any
# of them (or a backslash) is written escaped, which keeps distinct ids distinct.
_ID_UNSAFE = re.compile("[\x00-\x1f\x7f-\x9f\ud800-\udfff\ufffe\uffff\\\\]")


def _node_id(node: str) -> str:
    return node.encode("unicode_escape").decode("ascii")


def _cleaned(value: object) -> object:
    if isinstance(value, str):
        return clean(value)
    if isinstance(value, list):
        return [_cleaned(v) for v in value]
    return value


def clean_graph(graph: nx.MultiDiGraph) -> nx.MultiDiGraph:
    """A copy of the graph whose node ids and string attributes are clean (see `clean`)."""
    copy = nx.relabel_nodes(graph, {n: _node_id(n) for n in graph
                                    if isinstance(n, str) and _ID_UNSAFE.search(n)}, copy=True)
    for _node, data in copy.nodes(data=True):
        data.update({k: _cleaned(v) for k, v in data.items()})
    for _u, _v, data in copy.edges(data=True):
        data.update({k: _cleaned(v) for k, v in data.items()})
    return copy


def printable(text: str) -> str:
    """Text for a terminal: escape codes and other controls shown as ``\\x1b``, not obeyed."""
    return _CONTROL.sub(lambda m: f"\\x{ord(m.group()):02x}" if ord(m.group()) < 0x100
                        else "\ufffd", text)
