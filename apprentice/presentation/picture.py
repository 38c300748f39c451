"""The knowledge graph as a picture for a report (png, svg), drawn with matplotlib.

Concepts flow left to right (problem -> cause -> solution, chains continuing further right),
contexts sit in the first column and people in the last. To stay readable with many triples the
picture draws, of all provenance edges, only who taught and who confirmed each triple's solution;
the full provenance is in the other formats.
"""

from __future__ import annotations

import io
import warnings

import matplotlib
import networkx as nx
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Patch
from matplotlib.path import Path

from apprentice.knowledge.graph import counts
from apprentice.presentation.layout import COLOURS, EDGE_STYLES, Layout, drawn_edges, layered

FONT = 9.0  # points
CHAR = FONT * 0.56 / 72  # inches per character, near enough for DejaVu Sans
ROW = 0.46  # inches between rows
GAP = 0.9  # inches between columns
BOX_H = 0.30  # inches


def draw(graph: nx.MultiDiGraph, fmt: str) -> bytes | str:
    """Draw the graph; png gives bytes, svg gives text (with its labels as real text)."""
    edges = drawn_edges(graph)
    layout = layered(graph, [(u, v) for u, v, _kind in edges])
    widths = {n: len(d["label"]) * CHAR + 0.3 for n, d in graph.nodes(data=True)}
    left = _column_lefts(layout, widths)
    col_width = _column_widths(layout, widths)
    width = max(left[-1] + col_width[-1], 4.0) if left else 6.0
    height = max(layout.rows, 3) * ROW + 1.1  # room for the title and the legend

    def centre(node: str) -> tuple[float, float]:
        col, row = layout.positions[node]
        return left[col] + col_width[col] / 2, row * ROW + ROW / 2

    figure = Figure(figsize=(width + 0.4, height))
    axes = figure.add_axes((0.2 / (width + 0.4), 0.0, width / (width + 0.4), 1 - 1.0 / height))
    axes.set_xlim(0, width)
    axes.set_ylim(max(layout.rows, 3) * ROW, 0)  # row 0 at the top
    axes.axis("off")
    for u, v, kind in edges:
        via = [(left[c], left[c] + col_width[c], r * ROW + ROW / 2)
               for c, r in layout.routes.get((u, v), [])]
        _edge(axes, centre(u), widths[u], centre(v), widths[v], kind, via)
    for node, data in graph.nodes(data=True):
        _box(axes, centre(node), widths[node], data)
    _title_and_legend(figure, graph)
    out = io.BytesIO()
    # svg.fonttype none keeps SVG labels as <text>: searchable, and parseable by tests
    # A glyph the font lacks (an emoji someone typed) is drawn as a box, not warned about in
    # lines of Python on the person's terminal.
    with matplotlib.rc_context({"svg.fonttype": "none"}), warnings.catch_warnings():
        warnings.filterwarnings("ignore", r"Glyph \d+ .* missing from font", UserWarning)
        figure.savefig(out, format=fmt, dpi=130, facecolor="white")
    return out.getvalue() if fmt == "png" else out.getvalue().decode("utf-8")


def _column_widths(layout: Layout, widths: dict[str, float]) -> list[float]:
    result = [0.8] * layout.columns
    for node, (col, _row) in layout.positions.items():
        result[col] = max(result[col], widths[node])
    return result


def _column_lefts(layout: Layout, widths: dict[str, float]) -> list[float]:
    lefts, x = [], 0.0
    for width in _column_widths(layout, widths):
        lefts.append(x)
        x += width + GAP
    return lefts


def _edge(axes: object, start: tuple[float, float], w_start: float, end: tuple[float, float],
          w_end: float, kind: str, via: list[tuple[float, float, float]]) -> None:
    """One edge as smooth curves between waypoints, straight through its free slots.

    Args:
        via: (x entering, x leaving, y) of each slot the edge passes on its way.
    """
    colour, style, width, _text = EDGE_STYLES[kind]
    if end[0] <= start[0]:  # an edge closing a cycle goes back: loop it below the boxes
        x1, y1, x2, y2 = start[0], start[1] + BOX_H / 2, end[0], end[1] + BOX_H / 2
        bend = (x1 - x2) / 4 + ROW
        points = [(x1, y1), (x1, y1 + bend), (x2, y2 + bend), (x2, y2)]
        codes = [Path.MOVETO] + [Path.CURVE4] * 3
    else:
        stops = [(start[0], start[0] + w_start / 2, start[1]), *via,
                 (end[0] - w_end / 2, end[0], end[1])]
        points, codes = [(stops[0][1], stops[0][2])], [Path.MOVETO]
        for (_a, x1, y1), (x2, x3, y2) in zip(stops, stops[1:], strict=False):
            dx = (x2 - x1) / 2
            points += [(x1 + dx, y1), (x2 - dx, y2), (x2, y2)]
            codes += [Path.CURVE4] * 3
            if (x2, y2) != (stops[-1][0], stops[-1][2]):  # straight through a slot
                points.append((x3, y2))
                codes.append(Path.LINETO)
    arrow = "-|>" if kind in ("causes", "solved_by") else "-"
    axes.add_patch(FancyArrowPatch(  # type: ignore[attr-defined]
        path=Path(points, codes), arrowstyle=arrow, mutation_scale=10, color=colour,
        linestyle=style, linewidth=width, zorder=1, alpha=0.85))


def _box(axes: object, centre: tuple[float, float], width: float, data: dict[str, object]) -> None:
    x, y = centre
    kind = str(data["kind"])
    roles = data.get("roles", [])
    chain = isinstance(roles, list) and "problem" in roles and "cause" in roles
    axes.add_patch(FancyBboxPatch(  # type: ignore[attr-defined]
        (x - width / 2, y - BOX_H / 2), width, BOX_H, boxstyle="round,pad=0,rounding_size=0.08",
        facecolor=COLOURS[kind], edgecolor=COLOURS["problem"] if chain else "#333333",
        linewidth=2.2 if chain else 0.8, zorder=2))
    # parse_math off: a label with two dollar signs is what someone said, not mathtext
    axes.text(x, y, str(data["label"]), ha="center", va="center", fontsize=FONT,  # type: ignore[attr-defined]
              zorder=3, color="#111111", parse_math=False)


def _title_and_legend(figure: Figure, graph: nx.MultiDiGraph) -> None:
    n = counts(graph)
    figure.suptitle(f"What the robot learned: {n['triple']} triples, {n['person']} people",
                    x=0.02, y=0.995, ha="left", va="top", fontsize=12, fontweight="bold")
    handles: list[Patch | Line2D] = [
        Patch(facecolor=c, edgecolor="#333333", label=k) for k, c in COLOURS.items()]
    handles.append(Patch(facecolor=COLOURS["cause"], edgecolor=COLOURS["problem"], linewidth=2.2,
                         label="cause that is also a problem (chain)"))
    handles += [Line2D([], [], color=c, linestyle=s, linewidth=w, label=t)  # type: ignore[arg-type]
                for c, s, w, t in EDGE_STYLES.values()]
    figure.legend(handles=handles, loc="upper left", bbox_to_anchor=(0.01, 1 - 0.45 /
                  figure.get_figheight()), ncol=6, fontsize=8, frameon=False,
                  handlelength=2.2, columnspacing=1.2)
