"""The knowledge graph as one self-contained, interactive HTML page.

Everything is inline (styles, script, data) and the page references nothing outside itself, so it
opens on a robot with no network. It is plain SVG and a little JavaScript, not a graph library:
pyvis's "inline" mode still fetches Bootstrap from a CDN. The layout is the pictures' layout;
the page adds zoom (wheel), pan (drag the background), drag a node, and click a node to read its
provenance: who taught each part, when, in which words, and who confirmed it. Opening
``page.html#node=concept:freeze`` shows that node's provenance straight away.
"""

from __future__ import annotations

import html
import json
from datetime import datetime

import networkx as nx

from apprentice.knowledge.graph import counts
from apprentice.presentation.layout import COLOURS, EDGE_STYLES, drawn_edges, layered

CHAR_PX = 7.2  # pixels per character at the page's 13px font
ROW_PX = 46
GAP_PX = 90


def _when(iso: str) -> str:
    return datetime.fromisoformat(iso).strftime("%Y-%m-%d %H:%M")


def _triples(graph: nx.MultiDiGraph) -> dict[int, dict[str, object]]:
    """What the page tells about each triple, collected from its edges."""
    label = {n: d["label"] for n, d in graph.nodes(data=True)}
    triples: dict[int, dict[str, object]] = {}
    for u, v, d in graph.edges(data=True):
        t = triples.setdefault(d["triple"], {"id": d["triple"], "credits": [], "contexts": [],
                                             "nodes": set()})
        kind = d["kind"]
        if kind == "causes":
            t.update(problem=label[u], cause=label[v])
        elif kind == "solved_by":
            t["solution"] = label[v]
        elif kind == "in_context":
            t["contexts"].append(label[v])  # type: ignore[attr-defined]
        else:
            t["support"] = d["support"]
            part = d.get("part", "confirmation")
            t["credits"].append({"part": part, "person": label[v], "at": _when(d["at"]),  # type: ignore[attr-defined]
                                 "said": d.get("said", "")})
        t["nodes"].update((u, v))  # type: ignore[attr-defined]
    return triples


def _data(graph: nx.MultiDiGraph) -> dict[str, object]:
    edges = drawn_edges(graph)
    layout = layered(graph, [(u, v) for u, v, _k in edges])
    width = {n: len(d["label"]) * CHAR_PX + 24 for n, d in graph.nodes(data=True)}
    cols = [80.0] * layout.columns
    for node, (col, _row) in layout.positions.items():
        cols[col] = max(cols[col], width[node])
    lefts = [sum(cols[:i]) + GAP_PX * i + 20 for i in range(layout.columns)]
    triples = _triples(graph)
    nodes = []
    for node, data in graph.nodes(data=True):
        col, row = layout.positions[node]
        nodes.append({
            "id": node, "label": data["label"], "kind": data["kind"],
            "roles": data.get("roles", []), "forms": data.get("forms", []),
            "x": lefts[col] + cols[col] / 2, "y": row * ROW_PX + 30, "w": width[node],
            "triples": sorted(t for t, v in triples.items() if node in v["nodes"])})  # type: ignore[operator]
    links = [{"from": u, "to": v, "kind": k,
              "via": [[lefts[c], lefts[c] + cols[c], r * ROW_PX + 30]
                      for c, r in layout.routes.get((u, v), [])]} for u, v, k in edges]
    for t in triples.values():
        t.pop("nodes")
    return {"nodes": nodes, "edges": links, "triples": triples, "counts": counts(graph),
            "colours": COLOURS,
            "edgeStyles": {k: [c, s, w, text] for k, (c, s, w, text) in EDGE_STYLES.items()}}


def page(graph: nx.MultiDiGraph, title: str = "What the robot learned") -> str:
    """The whole page as one string."""
    # '<' is escaped so no phrase a person taught can close the script element.
    data = json.dumps(_data(graph), ensure_ascii=False).replace("<", "\\u003c")
    # The data goes in last: a phrase that reads "%SCRIPT%" must stay a phrase.
    return (TEMPLATE.replace("%TITLE%", html.escape(title)).replace("%SCRIPT%", SCRIPT)
            .replace("%STYLE%", STYLE).replace("%DATA%", data))


STYLE = """
body { margin: 0; font: 13px/1.4 "DejaVu Sans", Helvetica, Arial, sans-serif; color: #222;
       display: flex; height: 100vh; }
#stage { flex: 1; position: relative; background: #fafafa; overflow: hidden; }
#stage svg { width: 100%; height: 100%; cursor: grab; }
#side { width: 340px; border-left: 1px solid #ddd; padding: 12px 16px; overflow-y: auto; }
h1 { font-size: 16px; margin: 0 0 4px; }
.counts { color: #555; margin-bottom: 8px; }
.legend span { display: inline-block; margin: 2px 8px 2px 0; }
.legend i { display: inline-block; width: 14px; height: 10px; border: 1px solid #333;
            border-radius: 3px; margin-right: 4px; vertical-align: -1px; }
.node rect { stroke-width: 0.8; }  /* the stroke colour is per node */
.node.chain rect { stroke-width: 2.4; }
.node.selected rect { stroke: #000 !important; stroke-width: 3; }
.node text { pointer-events: none; font-size: 13px; }
.node { cursor: pointer; }
.triple { border-top: 1px solid #eee; padding: 6px 0; }
.triple b { font-weight: 600; }
.credit { margin-left: 10px; color: #333; }
.said { color: #666; font-style: italic; }
button { margin-top: 6px; }
"""

TEMPLATE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>%TITLE%</title>
<style>%STYLE%</style>
</head>
<body>
<div id="stage"><svg id="graph"><defs id="defs"></defs><g id="view"></g></svg></div>
<div id="side">
  <h1>%TITLE%</h1>
  <div class="counts" id="counts"></div>
  <div class="legend" id="legend"></div>
  <button id="reset">Reset view</button>
  <div id="info"><p>Click a node to see who taught it, when and in which words.
  Scroll to zoom, drag the background to move, drag a node to place it.</p></div>
</div>
<script id="knowledge" type="application/json">%DATA%</script>
<script>%SCRIPT%</script>
</body>
</html>
"""

SCRIPT = r"""
"use strict";
const data = JSON.parse(document.getElementById("knowledge").textContent);
const svg = document.getElementById("graph"), view = document.getElementById("view");
const NS = svg.namespaceURI;  // the SVG namespace, taken from the page rather than written out
const byId = new Map(data.nodes.map(n => [n.id, n]));
let zoom = {x: 0, y: 0, k: 1};

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}
function curve(x1, y1, x2, y2) {
  const dx = (x2 - x1) / 2;
  return ` C ${x1 + dx} ${y1} ${x2 - dx} ${y2} ${x2} ${y2}`;
}
function pathOf(edge) {
  const a = byId.get(edge.from), b = byId.get(edge.to);
  if (b.x <= a.x) {  // an edge closing a cycle loops back below the boxes
    const bend = (a.x - b.x) / 4 + 40;
    return `M ${a.x} ${a.y + 15} C ${a.x} ${a.y + bend} ${b.x} ${b.y + bend} ${b.x} ${b.y + 15}`;
  }
  let d = `M ${a.x + a.w / 2} ${a.y}`, x = a.x + a.w / 2, y = a.y;
  for (const [xin, xout, vy] of edge.via) { d += curve(x, y, xin, vy) + ` L ${xout} ${vy}`;
                                            x = xout; y = vy; }
  return d + curve(x, y, b.x - b.w / 2, b.y);
}
function draw() {
  view.replaceChildren();
  const marker = el("marker", {id: "arrow", viewBox: "0 0 10 10", refX: 10, refY: 5,
                               markerWidth: 7, markerHeight: 7, orient: "auto"},
                    document.getElementById("defs"));
  el("path", {d: "M 0 0 L 10 5 L 0 10 z", fill: "#555"}, marker);
  for (const e of data.edges) {
    const [colour, style, width] = data.edgeStyles[e.kind];
    const dash = style === "--" ? "6 4" : style === ":" ? "2 3" : "none";
    e.path = el("path", {d: pathOf(e), fill: "none", stroke: colour, "stroke-width": width * 1.3,
                         "stroke-dasharray": dash, opacity: 0.85}, view);
    if (e.kind === "causes" || e.kind === "solved_by") {
      e.path.setAttribute("marker-end", "url(#arrow)");
    }
  }
  for (const n of data.nodes) {
    const chain = n.roles.includes("problem") && n.roles.includes("cause");
    n.g = el("g", {class: "node" + (chain ? " chain" : ""), transform: `translate(${n.x},${n.y})`},
             view);
    el("rect", {x: -n.w / 2, y: -15, width: n.w, height: 30, rx: 7, fill: data.colours[n.kind],
                stroke: chain ? data.colours.problem : "#333"}, n.g);
    const t = el("text", {"text-anchor": "middle", "dominant-baseline": "central"}, n.g);
    t.textContent = n.label;
    n.g.addEventListener("pointerdown", ev => startDrag(ev, n));
  }
}
function apply() {
  view.setAttribute("transform", `translate(${zoom.x},${zoom.y}) scale(${zoom.k})`);
}
svg.addEventListener("wheel", ev => {
  ev.preventDefault();
  const f = Math.exp(-ev.deltaY * 0.0015), r = svg.getBoundingClientRect();
  const px = ev.clientX - r.left, py = ev.clientY - r.top;
  zoom.x = px - (px - zoom.x) * f; zoom.y = py - (py - zoom.y) * f; zoom.k *= f; apply();
}, {passive: false});
let drag = null;
function startDrag(ev, node) {
  ev.stopPropagation();
  drag = {node, x: ev.clientX, y: ev.clientY, moved: false};
}
svg.addEventListener("pointerdown", ev => { drag = {node: null, x: ev.clientX, y: ev.clientY}; });
window.addEventListener("pointermove", ev => {
  if (!drag) return;
  const dx = ev.clientX - drag.x, dy = ev.clientY - drag.y;
  drag.x = ev.clientX; drag.y = ev.clientY;
  if (Math.abs(dx) + Math.abs(dy) > 0) drag.moved = true;
  if (!drag.node) { zoom.x += dx; zoom.y += dy; apply(); return; }
  const n = drag.node;
  n.x += dx / zoom.k; n.y += dy / zoom.k;
  n.g.setAttribute("transform", `translate(${n.x},${n.y})`);
  for (const e of data.edges) if (e.from === n.id || e.to === n.id) {
    e.via = []; e.path.setAttribute("d", pathOf(e));  // a moved node gets direct edges
  }
});
window.addEventListener("pointerup", () => {
  if (drag && drag.node && !drag.moved) show(drag.node);
  drag = null;
});
function text(tag, content, parent, cls) {
  const e = document.createElement(tag);
  e.textContent = content; if (cls) e.className = cls; parent.appendChild(e); return e;
}
function show(n) {
  for (const m of data.nodes) m.g.classList.toggle("selected", m === n);
  const info = document.getElementById("info");
  info.replaceChildren();
  text("h2", n.label, info);
  const roles = n.roles.length > 1 ? " (" + n.roles.join(", ") + ")" : "";
  text("div", n.kind + roles, info, "counts");
  if (n.forms.length) text("div", "said as: " + n.forms.join(" / "), info, "said");
  for (const id of n.triples) {
    const t = data.triples[id], box = text("div", "", info, "triple");
    text("b", `#${t.id} ${t.problem} → ${t.cause} → ${t.solution || "?"}`, box);
    const where = t.contexts.length ? "; context " + t.contexts.join(", ") : "";
    text("div", `support ${t.support}${where}`, box, "credit");
    for (const c of t.credits) {
      const line = text("div", `${c.part}: ${c.person}, ${c.at}`, box, "credit");
      if (c.said) text("span", ` “${c.said}”`, line, "said");
    }
  }
}
function legend() {
  const c = data.counts;
  document.getElementById("counts").textContent =
    `${c.triple} triples: ${c.problem} problems, ${c.cause} causes, ${c.solution} solutions, ` +
    `${c.context} contexts, ${c.person} people`;
  const box = document.getElementById("legend");
  for (const [kind, colour] of Object.entries(data.colours)) {
    const s = text("span", "", box), i = document.createElement("i");
    i.style.background = colour; s.appendChild(i); s.appendChild(document.createTextNode(kind));
  }
  const s = text("span", "", box), i = document.createElement("i");
  i.style.background = data.colours.cause; i.style.border = `2px solid ${data.colours.problem}`;
  s.appendChild(i); s.appendChild(document.createTextNode("cause that is also a problem"));
}
function fit() {
  const r = svg.getBoundingClientRect();
  const w = Math.max(...data.nodes.map(n => n.x + n.w / 2), 1) + 20;
  const h = Math.max(...data.nodes.map(n => n.y + 15), 1) + 20;
  zoom.k = Math.min(r.width / w, r.height / h, 1.5);
  zoom.x = (r.width - w * zoom.k) / 2; zoom.y = (r.height - h * zoom.k) / 2; apply();
}
document.getElementById("reset").addEventListener("click", fit);
draw(); legend(); fit();
// page.html#node=concept:freeze opens with that node's provenance shown (links, screenshots)
const wanted = decodeURIComponent(location.hash.replace(/^#node=/, ""));
if (byId.has(wanted)) show(byId.get(wanted));
"""
