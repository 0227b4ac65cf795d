"""Write the plain-XML sources, stops and timetable of the ``y_line`` scenario.

``python tools/make_y_line.py [DIR]`` (default ``sumo_scenarios/y_line``) writes ``y.nod.xml``,
``y.edg.xml``, ``y.add.xml`` and ``y.rou.xml``; ``build_net.sh`` in the scenario folder then
builds ``y.net.xml`` with netconvert. The layout and the timetable are the tables below;
``sumo_scenarios/y_line/README.md`` describes them.

Two branches A (3 stations) and B (2 stations) merge at junction J1 into a trunk (4 stations)
that splits at junction J2 into the far branches C and D (2 stations each). One direction,
single track, x = chainage in m; the branches run at y = +-100 m and join the trunk (y = 0)
over a 500 m turnout edge whose ``length`` is set to its x extent, so x stays the chainage.
"""

from __future__ import annotations

import sys
from pathlib import Path

LINE_SPEED = 22.22  # 80 km/h
TURNOUT_SPEED = 16.67  # 60 km/h over the 500 m turnout edges at J1 and J2
BRANCH_Y = {"A": 100.0, "B": -100.0, "T": 0.0, "C": 100.0, "D": -100.0}

# Per line: the start node, then (edge, x of its end node, end node type, station, comment).
# A station edge is one block: home signal 5 m before the platform, exit signal 15 m after.
LINES = {
    "A": (
        0.0,
        [
            ("a00_A1", 455, "rail_signal", "A1", "exit A1"),
            ("a01", 800, "rail_signal", None, "block A1-A2"),
            ("a02", 1095, "rail_signal", None, "home A2"),
            ("a03_A2", 1455, "rail_signal", "A2", "exit A2"),
            ("a04", 1875, "rail_signal", None, "block A2-A3"),
            ("a05", 2295, "rail_signal", None, "home A3"),
            ("a06_A3", 2655, "rail_signal", "A3", "exit A3"),
            ("a07", 3100, "rail_signal", None, "approach J1 (turnout starts)"),
            ("a08", 3600, "J1", None, "turnout into J1"),
        ],
    ),
    "B": (
        1200.0,
        [
            ("b00_B1", 1655, "rail_signal", "B1", "exit B1"),
            ("b01", 2000, "rail_signal", None, "block B1-B2"),
            ("b02", 2295, "rail_signal", None, "home B2"),
            ("b03_B2", 2655, "rail_signal", "B2", "exit B2"),
            ("b04", 3100, "rail_signal", None, "approach J1 (turnout starts)"),
            ("b05", 3600, "J1", None, "turnout into J1"),
        ],
    ),
    "T": (
        3600.0,
        [
            ("t00", 3955, "rail_signal", None, "home T1"),
            ("t01_T1", 4315, "rail_signal", "T1", "exit T1"),
            ("t02", 4700, "rail_signal", None, "block T1-T2"),
            ("t03", 5095, "rail_signal", None, "home T2"),
            ("t04_T2", 5455, "rail_signal", "T2", "exit T2"),
            ("t05", 5855, "rail_signal", None, "block T2-T3"),
            ("t06", 6255, "rail_signal", None, "home T3"),
            ("t07_T3", 6615, "rail_signal", "T3", "exit T3"),
            ("t08", 7000, "rail_signal", None, "block T3-T4"),
            ("t09", 7395, "rail_signal", None, "home T4"),
            ("t10_T4", 7755, "rail_signal", "T4", "exit T4"),
            ("t11", 8100, "J2", None, "approach J2 (split signal)"),
        ],
    ),
}
for far in ("C", "D"):
    e = far.lower()
    LINES[far] = (
        8100.0,
        [
            (f"{e}00", 8500, "rail_signal", None, f"turnout J2-{far} end"),
            (f"{e}01", 8895, "rail_signal", None, f"home {far}1"),
            (f"{e}02_{far}1", 9255, "rail_signal", f"{far}1", f"exit {far}1"),
            (f"{e}03", 9650, "rail_signal", None, f"block {far}1-{far}2"),
            (f"{e}04", 10045, "rail_signal", None, f"home {far}2"),
            (f"{e}05_{far}2", 10405, "rail_signal", f"{far}2", f"exit {far}2"),
            (f"{e}06", 10605, "dead_end", None, "run-out, network end"),
        ],
    )

JUNCTIONS = {"J1": 3600.0, "J2": 8100.0}
STATION_NAMES = {
    "A1": "Ash Grove",
    "A2": "Abbey Road",
    "A3": "Alder Park",
    "B1": "Beacon Hill",
    "B2": "Brook Lane",
    "T1": "Junction Square",
    "T2": "Town Hall",
    "T3": "Theatre",
    "T4": "Tower Bridge",
    "C1": "Canal Street",
    "C2": "Castle Gate",
    "D1": "Docklands",
    "D2": "Dunes",
}
DWELL = {
    "A1": 30,
    "A2": 25,
    "A3": 35,
    "B1": 30,
    "B2": 28,
    "T1": 40,
    "T2": 32,
    "T3": 27,
    "T4": 38,
    "C1": 25,
    "C2": 33,
    "D1": 30,
    "D2": 40,
}

# Timetable: cycle k = 0..N_CYCLES-1 of CYCLE_S. A departs A1 at CYCLE_S k, B departs B1 at
# CYCLE_S k + B_OFFSET_S (so a B train reaches J1 about 40 s after the A train and can couple to
# it on the trunk).
CYCLE_S = 240
N_CYCLES = 15
B_OFFSET_S = 140
A_DEST = "CD"  # A of cycle k goes to A_DEST[k % 2]
B_DEST = "DDCC"  # B of cycle k goes to B_DEST[k % 4]
A_PAIRS = {0, 4, 8, 12}  # cycles in which A runs a pair (leader + follower, one route)
B_PAIRS = {2, 10}
FOLLOWER_POS = 330  # departPos of a pair's follower: leader at 440, 100 m train + 10 m gap

VTYPE = (
    '<vType id="metro" vClass="subway" length="100" minGap="10" maxSpeed="22.22" accel="2.0" '
    'decel="1.5" emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom" '
    'mass="383000" massFactor="1" maxTraction="766.0" maxPower="17100" '
    'resCoef_constant="4.50408" resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/>'
)
HEAD = '<?xml version="1.0" encoding="UTF-8"?>\n'
XSD = 'xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/{}"'


def _node_id(line: str, i: int) -> str:
    return f"n{line}{i:02d}"


def nodes_and_edges():
    """(nodes: id -> (x, y, type, comment), edges: [(id, from, to, x0, x1, speed, comment)])."""
    nodes = {j: (x, 0.0, "rail_signal", f"junction {j}") for j, x in JUNCTIONS.items()}
    edges = []
    for line, (x0, segs) in LINES.items():
        y = BRANCH_Y[line]
        start = {"A": _node_id("A", 0), "B": _node_id("B", 0), "T": "J1"}.get(line, "J2")
        if start not in nodes:
            nodes[start] = (x0, y, "dead_end", f"start of branch {line}")
        prev, px = start, x0
        for i, (eid, x, kind, _st, comment) in enumerate(segs, start=1):
            if kind in JUNCTIONS:
                node = kind
            else:
                node = _node_id(line, i)
                nodes[node] = (float(x), y, kind, comment)
            speed = TURNOUT_SPEED if eid in ("a08", "b05", "c00", "d00") else LINE_SPEED
            edges.append((eid, prev, node, px, float(x), speed, comment))
            prev, px = node, float(x)
    return nodes, edges


def write_network_sources(out: Path) -> None:
    nodes, edges = nodes_and_edges()
    lines = [
        HEAD + "<!-- y_line: branches A, B merge at J1; trunk; split at J2 into C, D. "
        "x = chainage in m (tools/make_y_line.py). -->\n",
        f"<nodes {XSD.format('nodes_file.xsd')}>\n",
    ]
    for nid, (x, y, kind, comment) in sorted(nodes.items(), key=lambda kv: (kv[1][0], -kv[1][1])):
        lines.append(
            f'    <node id="{nid}" x="{x:g}" y="{y:g}" type="{kind}"/> <!-- {comment} -->\n'
        )
    lines.append("</nodes>\n")
    (out / "y.nod.xml").write_text("".join(lines))
    lines = [
        HEAD + "<!-- Single track, vClass subway only. Edge ids ending in _Xn contain the "
        "platform of station Xn; a08/b05/c00/d00 are the turnouts (length = x extent). -->\n",
        f"<edges {XSD.format('edges_file.xsd')}>\n",
    ]
    for eid, fr, to, x0, x1, speed, _c in edges:
        length = f' length="{x1 - x0:g}"' if nodes[fr][1] != nodes[to][1] else ""
        kmh = round(speed * 3.6)
        lines.append(
            f'    <edge id="{eid}" from="{fr}" to="{to}" numLanes="1" speed="{speed}"{length} '
            f'allow="subway" spreadType="center"/> <!-- {x0:g}..{x1:g} m, {kmh} km/h -->\n'
        )
    lines.append("</edges>\n")
    (out / "y.edg.xml").write_text("".join(lines))


def stations():
    """station -> (edge, edge start x, startPos, endPos)."""
    out = {}
    for _line, (x0, segs) in LINES.items():
        px = x0
        for eid, x, _k, st, _c in segs:
            if st:
                first = eid.endswith("00_" + st)
                out[st] = (eid, px, 100.0 if first else 5.0, 440.0 if first else 345.0)
            px = float(x)
    return out


def write_additional(out: Path) -> None:
    lines = [HEAD, f"<additional {XSD.format('additional_file.xsd')}>\n"]
    for st, (eid, ex, a, b) in stations().items():
        lines.append(
            f'    <trainStop id="{st}" name="{STATION_NAMES[st]}" lane="{eid}_0" startPos="{a:g}" '
            f'endPos="{b:g}"/> <!-- km {(ex + (a + b) / 2) / 1000:.3f} (platform '
            f"{ex + a:g}..{ex + b:g} m) -->\n"
        )
    lines.append("</additional>\n")
    (out / "y.add.xml").write_text("".join(lines))


def route_edges(origin: str, dest: str) -> list[str]:
    return [e[0] for line in (origin, "T", dest) for e in LINES[line][1]]


def route_stations(origin: str, dest: str) -> list[str]:
    return [e[3] for line in (origin, "T", dest) for e in LINES[line][1] if e[3]]


def timetable():
    """[(id, origin, dest, depart, departPos, follower)] sorted by depart time."""
    trains = []
    count = {"A": 0, "B": 0}
    for k in range(N_CYCLES):
        for origin, t0, dest, pairs in (
            ("A", CYCLE_S * k, A_DEST[k % len(A_DEST)], A_PAIRS),
            ("B", CYCLE_S * k + B_OFFSET_S, B_DEST[k % len(B_DEST)], B_PAIRS),
        ):
            for j in range(2 if k in pairs else 1):
                trains.append(
                    (
                        f"{origin}{count[origin]:02d}",
                        origin,
                        dest,
                        t0,
                        440 - (440 - FOLLOWER_POS) * j,
                        j > 0,
                    )
                )
                count[origin] += 1
    trains.sort(key=lambda t: (t[3], t[0]))
    return trains


def write_routes(out: Path) -> None:
    lines = [
        HEAD,
        f"<routes {XSD.format('routes_file.xsd')}>\n",
        "    <!-- vType metro as in metro_line_one_way (Rail model, Table I physics). -->\n",
        f"    {VTYPE}\n",
    ]
    for o in "AB":
        for d in "CD":
            lines.append(f'    <route id="{o}_{d}" edges="{" ".join(route_edges(o, d))}"/>\n')
    for vid, o, d, depart, pos, follower in timetable():
        checks = ' insertionChecks="none"' if follower else ""
        lines.append(
            f'    <vehicle id="{vid}" type="metro" route="{o}_{d}" depart="{depart}" '
            f'departPos="{pos}" departSpeed="0" arrivalPos="max"{checks}>\n'
        )
        for st in route_stations(o, d):
            lines.append(f'        <stop busStop="{st}" duration="{DWELL[st]}"/>\n')
        lines.append("    </vehicle>\n")
    lines.append("</routes>\n")
    (out / "y.rou.xml").write_text("".join(lines))


def main(argv: list[str]) -> int:
    out = (
        Path(argv[0]) if argv else Path(__file__).resolve().parents[1] / "sumo_scenarios" / "y_line"
    )
    out.mkdir(parents=True, exist_ok=True)
    write_network_sources(out)
    write_additional(out)
    write_routes(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
