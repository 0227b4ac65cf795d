"""Longer platforms for "like for like" comparisons: make room in the net and move the trainStops.

Rule (:func:`lengthen_platforms`). A trainStop whose ``endPos`` is shorter than its required
platform length ``L`` needs ``delta = L - endPos + SLACK_M`` more track upstream. The station
edge's from-node (its home signal) moves upstream by ``delta``, and the stretch between the
previous anchor (the previous station edge's to-node, i.e. its exit signal, or the route's first
node) at chainage ``s_a`` and the home signal at ``s_h`` is compressed: every node in it moves to
the chainage ``s' = s_a + (s - s_a) * (s_h - delta - s_a) / (s_h - s_a)`` on the original route
polyline, so every edge of the stretch shrinks by the same factor and the route keeps its length.
The stretch must keep every edge >= ``min_edge_m``. A station on the route's first edge has no
upstream stretch: the route's first node moves upstream instead (the route gets longer).

The trainStop then gets ``endPos' = endPos + delta`` (the lane got longer at its start) and
``startPos = endPos' - L``. Other positions on the changed lanes follow: on a lengthened lane
``pos``/``startPos``/``endPos`` >= 0 shift by the length gained (negative ones count from the
unchanged lane end), on a compressed lane they scale with the lane. Edge ids, node types,
speeds, connections and signals are kept, so routes need no rewrite; only vehicles' positions on
the changed edges (``departPos``, stops with ``lane=``) do, and the returned shifts and scales
say how.
"""

from __future__ import annotations

import os
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from .. import atomic
from ..errors import ConfigError
from ..sumo.connection import SumoError

SLACK_M = 0.5
BUILD_OPTIONS = [
    "--no-turnarounds", "true",
    "--offset.disable-normalization", "true",
    "--output.street-names", "false",
    "--no-internal-links", "false",
]  # fmt: skip
POS_ATTRS = ("pos", "startPos", "endPos")
STRAIGHT_TOL_M = 0.01

ET.register_namespace("xsi", "http://www.w3.org/2001/XMLSchema-instance")


def lengthen_platforms(
    net_file: Path,
    additional_files: list[Path],
    route_edges: list[str],
    required_m: dict[str, float],
    out_dir: Path,
    min_edge_m: float = 20.0,
) -> dict:
    """Give every trainStop in ``required_m`` a platform of that length ending at its endPos.

    Writes the rebuilt net and the rewritten additional files (same file names) into ``out_dir``
    and returns ``{"edge_shift_m": {edge: metres gained at the lane start}, "edge_scale": {edge:
    new length / old length}, "stations": {trainStop: (startPos, endPos)}}``. Raises
    :class:`ConfigError` when a stretch cannot give the room, or its geometry is not supported
    (inner shape points, bends, branches at a moved node).
    """
    import sumolib

    net_file = Path(net_file)
    out_dir = atomic.check_out_dir(out_dir, "out_dir")
    old_net = sumolib.net.readNet(str(net_file))
    trees = {Path(p): _parse(p) for p in additional_files}
    stops = {el.get("id"): (p, el) for p, t in trees.items() for el in t.iter("trainStop")}
    edge_index = {e: i for i, e in enumerate(route_edges)}
    station_of = {}  # route edge index -> trainStop id on it
    for sid, (_, el) in stops.items():
        i = edge_index.get(_lane_edge(el))
        if i is not None:
            station_of.setdefault(i, sid)
    ends = {}
    delta_m = {}  # route edge index -> metres needed upstream of that station edge
    for sid, length_m in required_m.items():
        if sid not in stops or _lane_edge(stops[sid][1]) not in edge_index:
            raise ConfigError(
                f"trainStop {sid}",
                "no such trainStop on the route",
                ", ".join(map(str, additional_files)),
            )
        el = stops[sid][1]
        lane_m = old_net.getLane(el.get("lane")).getLength()
        ends[sid] = _abs_pos(el.get("endPos"), lane_m, lane_m)
        if ends[sid] < length_m:
            i = edge_index[_lane_edge(el)]
            delta_m[i] = max(delta_m.get(i, 0.0), length_m - ends[sid] + SLACK_M)

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        netconvert(["-s", str(net_file.resolve()), "--plain-output-prefix", "plain"], tmp)
        nod, edg = ET.parse(tmp / "plain.nod.xml"), ET.parse(tmp / "plain.edg.xml")
        nodes = {n.get("id"): n for n in nod.iter("node")}
        edges = {e.get("id"): e for e in edg.iter("edge")}
        unknown = [e for e in route_edges if e not in edges]
        if unknown:
            raise ConfigError("route_edges", f"edges {unknown} are not in the net", str(net_file))
        chain = [edges[route_edges[0]].get("from")] + [edges[e].get("to") for e in route_edges]
        for prev, e in zip(route_edges, route_edges[1:], strict=False):
            if edges[e].get("from") != edges[prev].get("to"):
                raise ConfigError("route_edges", f"{e} does not follow {prev}", str(net_file))
        xy = np.array([[float(nodes[n].get("x")), float(nodes[n].get("y"))] for n in chain])
        s_m = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])

        new_xy = {}  # chain index -> new (x, y)
        for i, delta in sorted(delta_m.items()):
            sid = next(k for k in required_m if edge_index[_lane_edge(stops[k][1])] == i)
            source = str(stops[sid][0])
            if i == 0:  # no upstream stretch: extend the first edge backwards
                _check_geometry(edges, xy, route_edges, chain, 0, 1, {chain[0]}, source, sid)
                u = (xy[1] - xy[0]) / s_m[1]
                new_xy[0] = xy[0] - delta * u
                continue
            prev = max((k for k in station_of if k < i), default=None)
            a = 0 if prev is None else prev + 1  # chain index of the anchor node
            stretch_m = s_m[i] - s_m[a]
            shortest_m = np.diff(s_m[a : i + 1]).min() if i > a else 0.0
            room_m = max(0.0, stretch_m * (1.0 - min_edge_m / shortest_m)) if i > a else 0.0
            if delta > room_m:
                anchor = "the route start" if prev is None else f"{station_of[prev]}'s exit"
                raise ConfigError(
                    f"trainStop {sid}",
                    f"a {required_m[sid]:.1f} m platform needs {delta - SLACK_M:.1f} m more "
                    f"track upstream, but the {stretch_m:.1f} m between {anchor} and {sid}'s "
                    f"home signal leave room for {room_m:.1f} m at most (every edge "
                    f">= {min_edge_m:.1f} m)",
                    source,
                )
            moved = set(chain[a + 1 : i + 1])
            _check_geometry(edges, xy, route_edges, chain, a, i + 1, moved, source, sid)
            new_s = s_m[a] + (s_m[a + 1 : i + 1] - s_m[a]) * (stretch_m - delta) / stretch_m
            for k, s in zip(range(a + 1, i + 1), new_s, strict=True):
                new_xy[k] = (np.interp(s, s_m, xy[:, 0]), np.interp(s, s_m, xy[:, 1]))
        for k, (x, y) in new_xy.items():
            nodes[chain[k]].set("x", f"{x:.3f}")
            nodes[chain[k]].set("y", f"{y:.3f}")
        nod.write(tmp / "plain.nod.xml", encoding="UTF-8", xml_declaration=True)
        out_net = tmp / net_file.name
        netconvert(
            ["--node-files", "plain.nod.xml", "--edge-files", "plain.edg.xml",
             "--connection-files", "plain.con.xml", "--tllogic-files", "plain.tll.xml",
             "--output-file", out_net.name, *BUILD_OPTIONS],
            tmp,
        )  # fmt: skip
        new_net = sumolib.net.readNet(str(out_net))
        net_text = out_net.read_text()

    old_len = {e: old_net.getEdge(e).getLength() for e in route_edges}
    new_len = {e: new_net.getEdge(e).getLength() for e in route_edges}
    shift_m = {e: new_len[e] - old_len[e] for i, e in enumerate(route_edges) if i in delta_m}
    scale = {
        e: new_len[e] / old_len[e]
        for e in route_edges
        if e not in shift_m and abs(new_len[e] - old_len[e]) > 1e-6
    }
    for path, tree in trees.items():
        for el in tree.iter():
            _move_positions(el, shift_m, scale, str(path))
    stations = {}
    for sid, length_m in required_m.items():
        el = stops[sid][1]
        end_m = ends[sid] + shift_m.get(_lane_edge(el), 0.0)
        stations[sid] = (end_m - length_m, end_m)
        el.set("startPos", _fmt(end_m - length_m))
        el.set("endPos", _fmt(end_m))
        lane_m = new_net.getLane(el.get("lane")).getLength()
        if end_m - length_m < -1e-6 or end_m > lane_m + 1e-6:
            raise RuntimeError(f"{sid}: platform {stations[sid]} does not fit its {lane_m} m lane")
    gained_m = shift_m.get(route_edges[0], 0.0)
    if abs(sum(new_len.values()) - sum(old_len.values()) - gained_m) > 0.1:
        raise RuntimeError("the rebuilt route length differs from the original")

    atomic.write_text(out_dir / net_file.name, net_text)
    for path, tree in trees.items():
        text = ET.tostring(tree.getroot(), encoding="unicode")
        atomic.write_text(out_dir / path.name, f'<?xml version="1.0" encoding="UTF-8"?>\n{text}\n')
    return {"edge_shift_m": shift_m, "edge_scale": scale, "stations": stations}


def netconvert(args: list[str], cwd: Path) -> None:
    """Run the eclipse-sumo wheel's netconvert in ``cwd`` (SUMO_HOME set for the child only)."""
    import sumo
    import sumolib

    env = {**os.environ, "SUMO_HOME": os.environ.get("SUMO_HOME") or sumo.SUMO_HOME}
    proc = subprocess.run(
        [sumolib.checkBinary("netconvert"), *args], cwd=cwd, env=env, capture_output=True, text=True
    )
    if proc.returncode != 0:
        raise SumoError(f"netconvert {' '.join(args)} failed: {proc.stderr.strip()[-2000:]}")


def _parse(path) -> ET.ElementTree:
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
    tree = ET.parse(path, parser)
    root = tree.getroot()
    note = ET.Comment(
        " positions rewritten by vc_traci lengthen_platforms; other comments are old "
    )
    note.tail = root.text
    root.insert(0, note)
    return tree


def _lane_edge(el) -> str | None:
    lane = el.get("lane")
    return _edge_of(lane) if lane else None


def _abs_pos(value, lane_m: float, default_m: float) -> float:
    if value is None:
        return default_m
    v = float(value)
    return v + lane_m if v < 0 else v


def _fmt(v: float) -> str:
    return f"{v:.2f}"


def _move_positions(el, shift_m: dict, scale: dict, source: str) -> None:
    """Shift (lengthened lane) or scale (compressed lane) the positions of one element."""
    lanes = el.get("lanes", "").split()
    if any(_edge_of(ln) in shift_m or _edge_of(ln) in scale for ln in lanes):
        if any(a in el.attrib for a in POS_ATTRS):
            raise ConfigError(
                f"{el.tag} {el.get('id')}", "positions on several changed lanes are not supported",
                source,
            )  # fmt: skip
    edge = _lane_edge(el)
    if edge in shift_m:
        for a in POS_ATTRS:
            if a in el.attrib and float(el.get(a)) >= 0:
                el.set(a, _fmt(float(el.get(a)) + shift_m[edge]))
    elif edge in scale:
        for a in (*POS_ATTRS, "length") if el.tag == "laneAreaDetector" else POS_ATTRS:
            if a in el.attrib:
                el.set(a, _fmt(float(el.get(a)) * scale[edge]))


def _edge_of(lane: str) -> str:
    return lane.rsplit("_", 1)[0]


def _check_geometry(edges, xy, route_edges, chain, a, b, moved, source, sid) -> None:
    """Nodes chain[a..b] must lie on one straight line, with straight edges, and the moved
    nodes must have no edges off the route."""
    touched = route_edges[a:b]
    line = xy[b] - xy[a]
    rel = xy[a : b + 1] - xy[a]
    off_m = np.abs(line[0] * rel[:, 1] - line[1] * rel[:, 0]) / np.hypot(*line)
    shaped = [e for e in touched if edges[e].get("shape")]
    branches = [
        e.get("id")
        for e in edges.values()
        if e.get("id") not in route_edges and {e.get("from"), e.get("to")} & moved
    ]
    if shaped or off_m.max() > STRAIGHT_TOL_M or branches:
        raise ConfigError(
            f"trainStop {sid}",
            f"cannot move the track upstream of it (edges {touched[0]}..{touched[-1]}): the "
            "generator supports only straight stretches without inner shape points or branches",
            source,
        )
