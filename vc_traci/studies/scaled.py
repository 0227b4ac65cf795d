"""Scaled copies of ``metro_line_one_way`` for the scale benchmark: about N trains on one network.

:func:`write_scaled_scenario` reads the metro_line_one_way sources (``metro.nod.xml``,
``metro.edg.xml``, ``metro.add.xml``, ``metro.rou.xml``, ``metro.sumocfg``, ``vc.toml``) and
writes a scenario folder with ``ceil(trains / TRAINS_PER_COPY)`` parallel copies of the line in
one network:

- copy ``j`` prefixes every node, edge, trainStop and route id with ``L<j>_`` and lies
  ``COPY_SPACING_M`` further in +y, so the copies never touch (no shared junctions);
- every copy runs the template's timetable pattern (its first convoy's vehicles: vType, departPos
  offsets, insertionChecks, stops and dwell times) at a headway scaled so the whole network holds
  about ``trains`` trains: ``headway = template headway * TRAINS_PER_COPY * copies / trains``;
- steady state from t = 0: the convoys that would already be on the line at t = 0 (virtual
  departures at ``phase - m * headway``, m >= 1) start at rest at the station the leader would
  be at by then (estimated from the route's speed limits and the vType's accel/decel, see
  :func:`leader_schedule`), leader at the platform end, followers behind it at the template's
  front-to-front spacing, with ``departEdge`` the station edge's route index and only their
  stops from that station on. Later convoys depart at the line start on the headway;
- copy ``j`` is shifted in time by ``j * headway / copies``, so departures and arrivals
  (membership changes of the controller) are spread over the whole run rather than bunched.

Vehicle ids are ``L<j>_c<n>.<k>`` (copy j, convoy n of that copy, position k; 0 = leader) and the
written vc.toml's ``[convoys] id_pattern`` matches them. The vc.toml keeps every other table of
the template (``[controller]``, ``[train]``, ...) but drops ``[[t2t.delays]]`` (its follower id
is the template's). The sumocfg and vc.toml end at ``end_s``.
"""

from __future__ import annotations

import math
import re
import shutil
import statistics
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from .. import atomic
from ..config import find_scenario
from ..errors import ConfigError
from ..sumo.platforms import BUILD_OPTIONS, netconvert

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

TRAINS_PER_COPY = (
    12  # metro_line_one_way at its 300 s headway: 12.2 trains on the network (measured)
)
COPY_SPACING_M = 200.0  # y offset between copies [m]
NAME = "scaled"  # file stem of the written scenario files
ID_PATTERN = r"^(?P<convoy>L\d+_c\d+)\.(?P<position>\d+)$"
DROPPED_TABLES = ("convoys", "t2t.delays")  # template vc.toml tables not carried over

ET.register_namespace("xsi", "http://www.w3.org/2001/XMLSchema-instance")


@dataclass(frozen=True)
class ScaledInfo:
    """What :func:`write_scaled_scenario` built (times in s)."""

    folder: Path
    trains: int  # requested
    copies: int
    headway_s: float
    vehicles: int  # in the route file
    at_start: int  # trains departing at t = 0 (placed along the line or at its start)


def write_scaled_scenario(
    out_dir: str | Path,
    trains: int,
    end_s: float = 3600.0,
    template: str | Path = "metro_line_one_way",
) -> Path:
    """Write a scenario folder holding about ``trains`` trains on the network from t = 0 until
    ``end_s`` [s]; returns the folder (``python -m vc_traci run <folder>`` runs it)."""
    return build_scaled_scenario(out_dir, trains, end_s, template).folder


def build_scaled_scenario(
    out_dir: str | Path,
    trains: int,
    end_s: float = 3600.0,
    template: str | Path = "metro_line_one_way",
) -> ScaledInfo:
    """:func:`write_scaled_scenario`, returning what it built."""
    if isinstance(trains, bool) or not isinstance(trains, int) or trains < 1:
        raise ConfigError("trains", f"must be an integer >= 1, got {trains!r}")
    if not (isinstance(end_s, (int, float)) and math.isfinite(end_s) and end_s > 0):
        raise ConfigError("end_s", f"must be a number > 0, got {end_s!r}")
    src = find_scenario(template)
    out = atomic.check_out_dir(out_dir, "out_dir")
    t = _read_template(src)
    copies = math.ceil(trains / TRAINS_PER_COPY)
    headway_s = t.headway_s * TRAINS_PER_COPY * copies / trains
    schedule = leader_schedule(t)
    # A train's mean time on the network, by Little's law from the template's occupancy: the
    # convoys that departed less than this long ago are on the line at t = 0 (their followers,
    # which trail the leader, included: one that would be past the last stop starts there).
    life_s = TRAINS_PER_COPY * t.headway_s / len(t.members)

    nodes = ET.Element("nodes")
    edges = ET.Element("edges")
    stops = ET.Element("additional")
    routes = ET.Element("routes")
    for vt in t.vtypes:
        routes.append(vt)
    departures = []  # (depart s, copy, order, element)
    for j in range(copies):
        p = f"L{j}_"
        dy = j * COPY_SPACING_M
        for n in t.nodes:
            e = _copy(n, id=p + n.get("id"))
            e.set("y", _fmt(float(n.get("y", "0")) + dy))
            nodes.append(e)
        for ed in t.edges:
            e = _copy(
                ed, id=p + ed.get("id"), **{"from": p + ed.get("from"), "to": p + ed.get("to")}
            )
            if ed.get("shape"):
                e.set("shape", _shift_shape(ed.get("shape"), dy))
            edges.append(e)
        for st in t.stops:
            e = _copy(st, id=p + st.get("id"), lane=p + st.get("lane"))
            if st.get("name"):
                e.set("name", f"{st.get('name')} ({p[:-1]})")
            stops.append(e)
        route_id = p + t.route_id
        routes.append(ET.Element("route", id=route_id, edges=" ".join(p + x for x in t.route)))
        phase_s = j * headway_s / copies
        # Convoys already on the line at t = 0, oldest first (they are furthest along).
        m_max = math.floor((life_s + phase_s) / headway_s - 1e-9)
        starts = [(m, m * headway_s - phase_s) for m in range(m_max, 0, -1)]
        n_future = max(0, math.floor((end_s - phase_s) / headway_s) + 1)
        starts += [(-i, None) for i in range(n_future)]
        width = len(str(len(starts) - 1))
        used = set()
        for number, (m, elapsed_s) in enumerate(starts):
            convoy = f"{p}c{number:0{width}d}"
            if elapsed_s is None:  # departs at the line start, as in the template
                depart_s, station = phase_s - m * headway_s, 0
            else:
                depart_s, station = 0.0, schedule.station_at(elapsed_s)
                while station in used:  # never two convoys in one station block: the younger
                    station -= 1  # one waits further back
                if station < 0:
                    continue
                used.add(station)
            for k, member in enumerate(t.members):
                v = _vehicle(t, member, p, route_id, convoy, k, depart_s, station)
                departures.append((depart_s, j, number, k, v))
    departures.sort(key=lambda d: d[:4])
    for *_, v in departures:
        routes.append(v)

    _write_xml(out / f"{NAME}.nod.xml", nodes)
    _write_xml(out / f"{NAME}.edg.xml", edges)
    _write_xml(out / f"{NAME}.add.xml", stops)
    _write_xml(out / f"{NAME}.rou.xml", routes)
    netconvert(
        ["--node-files", f"{NAME}.nod.xml", "--edge-files", f"{NAME}.edg.xml",
         "--output-file", f"{NAME}.net.xml", *BUILD_OPTIONS],
        out,
    )  # fmt: skip
    _write_sumocfg(t, out, end_s)
    atomic.write_text(out / "vc.toml", _vc_toml(t, end_s, trains, copies, headway_s))
    if (src / "gui-settings.xml").is_file():
        shutil.copyfile(src / "gui-settings.xml", out / "gui-settings.xml")
    at_start = sum(1 for d in departures if d[0] == 0.0)
    return ScaledInfo(out, trains, copies, headway_s, len(departures), at_start)


# --- the template ---------------------------------------------------------------------------
@dataclass
class _Template:
    folder: Path
    sumocfg: Path
    sumocfg_root: ET.Element
    vc_text: str
    vc_data: dict
    nodes: list[ET.Element]
    edges: list[ET.Element]
    stops: list[ET.Element]  # trainStop/busStop elements
    vtypes: list[ET.Element]
    route_id: str
    route: list[str]  # edge ids
    members: list[ET.Element]  # the first convoy's vehicles, leader first
    headway_s: float  # leader to leader, the template's median
    stop_edges: list[int]  # route index of each stop of the first convoy, in order
    stop_end_m: list[float]  # its endPos on that edge
    edge_m: list[float]  # length of every route edge
    edge_speed: list[float]  # speed limit of every route edge [m/s]


def _read_template(src: Path) -> _Template:
    cfg_path = src / "vc.toml"
    if not cfg_path.is_file():
        raise ConfigError("template", f"no vc.toml in {src}")
    vc_text = cfg_path.read_text(encoding="utf-8")
    vc_data = tomllib.loads(vc_text)
    sumocfg = src / vc_data.get("sumocfg", next(iter(sorted(src.glob("*.sumocfg"))), "missing"))
    cfg_root = _parse(sumocfg)
    inputs = {el.tag: el.get("value", "") for el in cfg_root.iter() if el.get("value")}
    net = src / inputs["net-file"]
    plain = {"nod": net.with_name(net.name.replace(".net.xml", ".nod.xml"))}
    plain["edg"] = net.with_name(net.name.replace(".net.xml", ".edg.xml"))
    for key, path in plain.items():
        if not path.is_file():
            raise ConfigError("template", f"needs the plain-XML {key} file {path}")
    nodes = list(_parse(plain["nod"]).iter("node"))
    edges = list(_parse(plain["edg"]).iter("edge"))
    stops = [
        el
        for f in inputs.get("additional-files", "").split(",")
        if f.strip()
        for el in _parse(src / f.strip())
        if el.tag in ("trainStop", "busStop")
    ]
    vtypes, routes, vehicles = [], {}, []
    for f in inputs["route-files"].split(","):
        for el in _parse(src / f.strip()):
            if el.tag == "vType":
                vtypes.append(el)
            elif el.tag == "route":
                routes[el.get("id")] = el.get("edges").split()
            elif el.tag == "vehicle":
                vehicles.append(el)
    pattern = vc_data.get("convoys", {}).get("id_pattern")
    if not pattern:
        raise ConfigError("template", f"{cfg_path}: needs [convoys] id_pattern")
    rx = re.compile(pattern)
    convoys: dict[str, list[tuple[int, ET.Element]]] = {}
    for v in vehicles:
        m = rx.fullmatch(v.get("id"))
        if m:
            convoys.setdefault(m.group("convoy"), []).append((int(m.group("position")), v))
    if len(convoys) < 2:
        raise ConfigError("template", f"{src}: needs at least two convoys for the headway")
    ordered = sorted(convoys.values(), key=lambda c: float(min(c)[1].get("depart")))
    members = [v for _, v in sorted(ordered[0], key=lambda x: x[0])]
    leads = [float(min(c, key=lambda x: x[0])[1].get("depart")) for c in ordered]
    headway_s = statistics.median(b - a for a, b in zip(leads, leads[1:], strict=False))
    route_id = members[0].get("route")
    route = routes[route_id]

    xy = {n.get("id"): (float(n.get("x")), float(n.get("y", "0"))) for n in nodes}
    by_id = {e.get("id"): e for e in edges}
    edge_m, edge_speed = [], []
    for eid in route:
        e = by_id[eid]
        if e.get("length"):
            length = float(e.get("length"))
        else:
            pts = [xy[e.get("from")]]
            pts += [tuple(map(float, q.split(","))) for q in (e.get("shape") or "").split()]
            pts.append(xy[e.get("to")])
            length = sum(math.dist(a, b) for a, b in zip(pts, pts[1:], strict=False))
        edge_m.append(length)
        edge_speed.append(float(e.get("speed", "13.89")))
    stop_by_id = {s.get("id"): s for s in stops}
    stop_edges, stop_end_m = [], []
    for s in members[0].findall("stop"):
        st = stop_by_id[s.get("busStop") or s.get("trainStop")]
        edge = st.get("lane").rsplit("_", 1)[0]
        stop_edges.append(route.index(edge))
        stop_end_m.append(float(st.get("endPos")))
    return _Template(
        src, sumocfg, cfg_root, vc_text, vc_data, nodes, edges, stops, vtypes, route_id, route,
        members, headway_s, stop_edges, stop_end_m, edge_m, edge_speed,
    )  # fmt: skip


@dataclass(frozen=True)
class Schedule:
    """The leader's estimated timetable, from its first stop's arrival (t = 0) [s]."""

    arrival_s: list[float]  # at every stop of the template leader
    on_line_s: float  # until it leaves its last stop

    def station_at(self, elapsed_s: float) -> int:
        """The stop whose arrival is nearest to ``elapsed_s`` after the first."""
        return min(range(len(self.arrival_s)), key=lambda i: abs(self.arrival_s[i] - elapsed_s))


def leader_schedule(t: _Template) -> Schedule:
    """Arrival times at every stop of an undisturbed leader: per stretch between stops, every
    edge at its speed limit (capped by the vType's maxSpeed) plus the time lost accelerating
    to and braking from the stretch's top speed at the vType's accel and decel. An estimate
    for placing convoys at t = 0 (SUMO's Rail model accelerates at (F - R) / M, 1.99 m/s^2 at
    rest for metro's accel 2.0): tens of seconds off do not matter."""
    vt = next(v for v in t.vtypes if v.get("id") == t.members[0].get("type"))
    v_max = float(vt.get("maxSpeed", "1e9"))
    accel, decel = float(vt.get("accel", "1.0")), float(vt.get("decel", "1.0"))
    starts = [0.0]
    for length in t.edge_m:
        starts.append(starts[-1] + length)
    chain = [starts[e] + pos for e, pos in zip(t.stop_edges, t.stop_end_m, strict=True)]
    dwell = [float(s.get("duration", "0")) for s in t.members[0].findall("stop")]
    arrival, now = [0.0], dwell[0]
    for i in range(1, len(chain)):
        a, b = chain[i - 1], chain[i]
        run_s, top = 0.0, 0.0
        for k in range(len(t.edge_m)):
            lo, hi = max(a, starts[k]), min(b, starts[k + 1])
            if hi > lo:
                v = min(t.edge_speed[k], v_max)
                run_s += (hi - lo) / v
                top = max(top, v)
        run_s += top / (2 * accel) + top / (2 * decel)
        now += run_s
        arrival.append(now)
        now += dwell[i]
    return Schedule(arrival, now)


def _vehicle(t: _Template, member, p, route_id, convoy, k, depart_s, station) -> ET.Element:
    """Convoy member ``k``: departing at the line start like the template (``station`` 0) or
    at rest in ``station``'s platform, its stops from there on."""
    v = _copy(member, id=f"{convoy}.{k}", route=f"{route_id}", depart=_fmt(depart_s))
    for child in list(v):
        v.remove(child)
    if station > 0:
        lead_pos = float(t.members[0].get("departPos"))
        behind_m = lead_pos - float(member.get("departPos", lead_pos))
        pos = t.stop_end_m[station] - behind_m
        length = float(next(x for x in t.vtypes if x.get("id") == member.get("type")).get("length"))
        if pos - length < 0:
            raise ConfigError(
                "template",
                f"train {k} of a convoy does not fit on the edge of stop {station} "
                f"(departPos {pos:g} m, length {length:g} m)",
            )
        v.set("departPos", _fmt(pos))
        v.set("departEdge", str(t.stop_edges[station]))
        v.set("departSpeed", "0")
    for s in member.findall("stop")[station:]:
        e = _copy(s)
        for key in ("busStop", "trainStop", "containerStop", "parkingArea", "chargingStation"):
            if e.get(key):
                e.set(key, p + e.get(key))
        for key in ("lane", "edge"):
            if e.get(key):
                e.set(key, p + e.get(key))
        v.append(e)
    return v


# --- writing --------------------------------------------------------------------------------
def _write_sumocfg(t: _Template, out: Path, end_s: float) -> None:
    root = _copy_tree(t.sumocfg_root)
    names = {
        "net-file": f"{NAME}.net.xml",
        "route-files": f"{NAME}.rou.xml",
        "additional-files": f"{NAME}.add.xml",
    }
    for el in root.iter():
        if el.tag in names:
            el.set("value", names[el.tag])
        elif el.tag == "end":
            el.set("value", _fmt(end_s))
    _write_xml(out / f"{NAME}.sumocfg", root)


def _vc_toml(t: _Template, end_s: float, trains: int, copies: int, headway_s: float) -> str:
    """The template's vc.toml without its sumocfg/end_s keys and dropped tables, with ours."""
    kept, dropping, top = [], False, True
    header = re.compile(r"^\s*\[\[?\s*([A-Za-z0-9_.\-]+)\s*\]\]?\s*(#.*)?$")
    for line in t.vc_text.splitlines():
        m = header.match(line)
        if m:
            top = False
            dropping = any(
                m.group(1) == d or m.group(1).startswith(d + ".") for d in DROPPED_TABLES
            )
        if dropping:
            continue
        if top and re.match(r"^\s*(sumocfg|end_s)\s*=", line):
            continue
        kept.append(line)
    head = [
        f"# Generated by vc_traci.studies.scaled from {t.folder.name}: {copies} copies of the",
        f"# line, about {trains} trains on the network, a convoy every {headway_s:.1f} s per copy.",
        f'sumocfg = "{NAME}.sumocfg"',
        f"end_s = {float(end_s)!r}",
    ]
    body = "\n".join(kept).rstrip()
    tail = [
        "",
        "[convoys]",
        "# L<copy>_c<convoy>.<position> (0 = leader)",
        f"id_pattern = '{ID_PATTERN}'",
        "",
    ]
    text = "\n".join(head + [body] + tail)
    # What we kept must be the template's tables exactly (a line-based edit could go wrong).
    want = {k: v for k, v in t.vc_data.items() if k not in ("sumocfg", "end_s", "convoys")}
    if "t2t" in want:
        want["t2t"] = {k: v for k, v in want["t2t"].items() if k != "delays"}
        if not want["t2t"]:
            del want["t2t"]
    got = tomllib.loads(text)
    got = {k: v for k, v in got.items() if k not in ("sumocfg", "end_s", "convoys")}
    if got != want:
        raise RuntimeError(f"rewriting {t.folder / 'vc.toml'} changed its tables")
    return text


def _parse(path: Path) -> ET.Element:
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
    return ET.parse(path, parser).getroot()


def _copy(el: ET.Element, **attrs) -> ET.Element:
    """A shallow copy of ``el`` (attributes, children; no tail) with ``attrs`` set."""
    e = ET.Element(el.tag, dict(el.attrib))
    e.extend(_copy_tree(c) for c in el if isinstance(c.tag, str))
    for k, v in attrs.items():
        e.set(k, v)
    return e


def _copy_tree(el: ET.Element) -> ET.Element:
    e = ET.Element(el.tag, dict(el.attrib)) if isinstance(el.tag, str) else ET.Comment(el.text)
    e.text = el.text
    e.extend(_copy_tree(c) for c in el)
    return e


def _shift_shape(shape: str, dy: float) -> str:
    pts = [q.split(",") for q in shape.split()]
    return " ".join(",".join([x, _fmt(float(y) + dy), *rest]) for x, y, *rest in pts)


def _fmt(x: float) -> str:
    return f"{x:.2f}".rstrip("0").rstrip(".") if x != int(x) else str(int(x))


def _write_xml(path: Path, root: ET.Element) -> None:
    ET.indent(root, space="    ")
    text = ET.tostring(root, encoding="unicode")
    atomic.write_text(path, f'<?xml version="1.0" encoding="UTF-8"?>\n{text}\n')
