"""Generate the ``circuit`` scenario: a one-direction metro loop fed by three entry branches.

``python tools/make_circuit.py OUT_DIR [--trains 30] [--seed 1] [--p-exit 0.7]`` or, from Python,
``write_circuit(out_dir, n_trains=30, seed=1)``: writes the plain-XML network sources, builds
``circuit.net.xml`` with the netconvert of the eclipse-sumo wheel, and writes the stops,
rerouters, timetable, ``circuit.sumocfg`` (no end time), ``vc.toml`` and ``gui-settings.xml``.

Layout (s = distance along the loop, counter-clockwise, from the exit junction X):

- a circular loop of 4300 m (radius 684.4 m), single track, driven counter-clockwise;
- five loop stations L1..L5 (340 m platforms, each in its own 360 m block);
- three entry branches E1, E2, E3, each a depot platform (the trains' first stop, where they are
  inserted) and a turnout joining the loop at its merge junction M1, M2, M3;
- one exit junction X where the exit branch leaves the loop inward to a dead end;
- fixed-block ``rail_signal`` nodes: a home/exit signal pair around every platform, the merge
  and exit junctions, and block signals so that no block is longer than 200 m;
- a ``<rerouter>`` on the loop edge that ends at X (``lp_rr``): with probability ``p_exit`` a train
  leaves by the exit branch (route ``lap_exit``), otherwise it runs one more lap with stops at
  L1..L5 and comes back to ``lp_rr``, where it draws again (route ``lap_more``, whose stops the
  rerouter adds, as SUMO's ``generateContinuousRerouters.py`` does). Convoy trains (vType
  ``metro_vc``, physics identical to ``metro``) are not rerouted: a convoy's trains must keep one
  route, so they run a fixed ``CONVOY_LAPS`` extra laps.

The vTypes copy metro_line_one_way's ``metro`` (Rail model, 100 m trains, Table I physics).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

LOOP_M = 4300.0
R = LOOP_M / (2 * math.pi)
CENTRE = (R + 1500.0, R + 1500.0)
LINE_SPEED = 22.22
TURNOUT_SPEED = 16.67
ENTRY_CYCLE_S = 180.0  # a train (or a pair) from each branch every ENTRY_CYCLE_S ...
ENTRY_OFFSET_S = 60.0  # ... branch Ei offset by (i - 1) * ENTRY_OFFSET_S
CONVOY_LAPS = 1  # extra laps of a convoy (fixed route, not rerouted)
PAIR_EVERY = 4  # every PAIR_EVERY-th departure of branch E1 is a static convoy (a pair)

# Loop features by s: junctions and station blocks [home, exit]; the gaps between them are cut
# into blocks of at most MAX_BLOCK_M.
MERGES = {"M1": 150.0, "M2": 1900.0, "M3": 3500.0}
STATIONS = {"L1": 400.0, "L2": 1250.0, "L3": 2150.0, "L4": 2900.0, "L5": 3750.0}  # home signal s
STATION_NAMES = {
    "L1": "North Gate",
    "L2": "Observatory",
    "L3": "West Market",
    "L4": "Old Mill",
    "L5": "South Quay",
    "E1": "Depot East",
    "E2": "Depot West",
    "E3": "Depot South",
}
DWELL = {"L1": 30, "L2": 25, "L3": 35, "L4": 28, "L5": 32, "E1": 30, "E2": 30, "E3": 30}
MAX_BLOCK_M = 200.0
STATION_EDGE_M = 360.0
VTYPE = (
    'vClass="subway" length="100" minGap="10" maxSpeed="22.22" accel="2.0" decel="1.5" '
    'emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom" mass="383000" '
    'massFactor="1" maxTraction="766.0" maxPower="17100" resCoef_constant="4.50408" '
    'resCoef_linear="0.29726928" resCoef_quadratic="0.006128"'
)
HEAD = '<?xml version="1.0" encoding="UTF-8"?>\n'


def loop_point(s: float, offset: float = 0.0) -> tuple[float, float]:
    """The point at arc length s (from X, counter-clockwise), ``offset`` m outward."""
    a = s / R - math.pi / 2
    return (CENTRE[0] + (R + offset) * math.cos(a), CENTRE[1] + (R + offset) * math.sin(a))


def tangent(s: float) -> tuple[float, float]:
    a = s / R - math.pi / 2
    return (-math.sin(a), math.cos(a))


def loop_nodes() -> list[tuple[float, str, str]]:
    """[(s, node id, comment)] around the loop, X at s = 0."""
    feats = [(0.0, "X", "exit junction X (rerouter edge ends here)")]
    feats += [(s, m, f"merge junction {m}") for m, s in MERGES.items()]
    for st, s in STATIONS.items():
        feats += [(s, f"{st}h", f"home {st}"), (s + STATION_EDGE_M, f"{st}x", f"exit {st}")]
    feats.sort()
    out = []
    for i, (s, nid, c) in enumerate(feats):
        out.append((s, nid, c))
        nxt = feats[i + 1][0] if i + 1 < len(feats) else LOOP_M
        n = 1 if nid.endswith("h") else math.ceil((nxt - s) / MAX_BLOCK_M - 1e-9)
        for k in range(1, n):
            out.append((s + (nxt - s) * k / n, f"{nid}b{k}", f"block signal after {nid}"))
    return out


def loop_edges() -> list[tuple[str, str, str, float, float, str | None]]:
    """[(edge id, from, to, s0, s1, station)]; the edge into X is ``lp_rr`` (the rerouter's)."""
    nodes = loop_nodes()
    edges = []
    for i, (s0, a, _c) in enumerate(nodes):
        s1, b = (nodes[i + 1][0], nodes[i + 1][1]) if i + 1 < len(nodes) else (LOOP_M, "X")
        st = a[:-1] if a.endswith("h") and a[:-1] in STATIONS else None
        eid = "lp_rr" if b == "X" else f"lp{i:02d}" + (f"_{st}" if st else "")
        edges.append((eid, a, b, s0, s1, st))
    return edges


def arc_shape(s0: float, s1: float, step: float = 10.0) -> str:
    n = max(2, math.ceil((s1 - s0) / step) + 1)
    return " ".join(
        "{:.2f},{:.2f}".format(*loop_point(s0 + (s1 - s0) * k / (n - 1))) for k in range(n)
    )


def branch_geometry(merge: str):
    """Nodes and edges of entry branch for merge junction ``merge``: a depot edge with the
    platform, an approach, and a turnout into the loop (all outside the loop)."""
    i = merge[1]
    s = MERGES[merge]
    px, py = loop_point(s)
    tx, ty = tangent(s)
    nx, ny = (px - CENTRE[0]) / R, (py - CENTRE[1]) / R
    q = (px - 300 * tx + 80 * nx, py - 300 * ty + 80 * ny)
    b1 = (q[0] - 400 * tx, q[1] - 400 * ty)
    b0 = (q[0] - 855 * tx, q[1] - 855 * ty)
    nodes = [
        (f"E{i}s", b0, "dead_end", f"start of entry branch E{i}"),
        (f"E{i}x", b1, "rail_signal", f"exit E{i}"),
        (f"E{i}q", q, "rail_signal", f"approach {merge} (turnout starts)"),
    ]
    edges = [
        (f"en{i}_0_E{i}", f"E{i}s", f"E{i}x", None),
        (f"en{i}_1", f"E{i}x", f"E{i}q", None),
        (f"en{i}_2", f"E{i}q", merge, TURNOUT_SPEED),
    ]
    return nodes, edges


def exit_geometry():
    px, py = loop_point(0.0)
    tx, ty = tangent(0.0)
    nx, ny = (px - CENTRE[0]) / R, (py - CENTRE[1]) / R
    q = (px + 300 * tx - 80 * nx, py + 300 * ty - 80 * ny)
    end = (q[0] + 300 * tx - 250 * nx, q[1] + 300 * ty - 250 * ny)
    nodes = [
        ("Xq", q, "priority", "end of exit turnout"),
        ("Xend", end, "dead_end", "exit, network end"),
    ]
    edges = [("ex_0", "X", "Xq", TURNOUT_SPEED), ("ex_1", "Xq", "Xend", None)]
    return nodes, edges


def write_network(out: Path, unsignalled_merges: bool = False) -> None:
    nod = [
        HEAD,
        "<!-- circuit: counter-clockwise loop, 3 entry branches, 1 exit "
        "(tools/make_circuit.py) -->\n<nodes>\n",
    ]
    edg = [HEAD, "<edges>\n"]
    for s, nid, c in loop_nodes():
        x, y = loop_point(s)
        kind = "priority" if unsignalled_merges and nid in MERGES else "rail_signal"
        nod.append(
            f'    <node id="{nid}" x="{x:.2f}" y="{y:.2f}" type="{kind}"/> '
            f"<!-- s = {s:.0f} m, {c} -->\n"
        )
    for eid, a, b, s0, s1, st in loop_edges():
        edg.append(
            f'    <edge id="{eid}" from="{a}" to="{b}" numLanes="1" speed="{LINE_SPEED}" '
            f'allow="subway" spreadType="center" shape="{arc_shape(s0, s1)}"/> '
            f"<!-- s {s0:.0f}..{s1:.0f} m{', station ' + st if st else ''} -->\n"
        )
    geoms = [branch_geometry(m) for m in MERGES] + [exit_geometry()]
    for nodes, edges in geoms:
        for nid, (x, y), kind, c in nodes:
            nod.append(
                f'    <node id="{nid}" x="{x:.2f}" y="{y:.2f}" type="{kind}"/> <!-- {c} -->\n'
            )
        for eid, a, b, speed in edges:
            edg.append(
                f'    <edge id="{eid}" from="{a}" to="{b}" numLanes="1" '
                f'speed="{speed or LINE_SPEED}" allow="subway" spreadType="center"/>\n'
            )
    (out / "circuit.nod.xml").write_text("".join(nod) + "</nodes>\n")
    (out / "circuit.edg.xml").write_text("".join(edg) + "</edges>\n")
    from vc_traci.sumo.platforms import BUILD_OPTIONS, netconvert

    netconvert(
        [
            "--node-files",
            "circuit.nod.xml",
            "--edge-files",
            "circuit.edg.xml",
            "--output-file",
            "circuit.net.xml",
            *BUILD_OPTIONS,
        ],
        out,
    )


def loop_sequence(start_edge_index: int, end_edge: str = "lp_rr") -> list[tuple[str, str | None]]:
    """Loop edges from index ``start_edge_index`` up to and including ``end_edge``."""
    edges = loop_edges()
    seq = []
    i = start_edge_index
    while True:
        e = edges[i % len(edges)]
        seq.append((e[0], e[5]))
        if e[0] == end_edge:
            return seq
        i += 1


def merge_edge_index(merge: str) -> int:
    return next(k for k, e in enumerate(loop_edges()) if e[1] == merge)


def full_lap() -> list[tuple[str, str | None]]:
    """From the edge after lp_rr around to lp_rr."""
    return loop_sequence(0)


def entry_route(branch: int, extra_laps: int) -> tuple[list[str], list[str]]:
    i = str(branch)
    edges = [f"en{i}_0_E{i}", f"en{i}_1", f"en{i}_2"]
    seq = loop_sequence(merge_edge_index(f"M{i}"))
    for _ in range(extra_laps):
        seq += full_lap()
    seq += [("ex_0", None), ("ex_1", None)]
    stops = [f"E{i}"] + [st for _e, st in seq if st]
    return edges + [e for e, _ in seq], stops


def timetable(n_trains: int) -> list[tuple[str, int, float, int, bool]]:
    """[(id, branch, depart, departPos, is convoy)]: departures from E1, E2, E3 in turn."""
    trains, count, k = [], 0, 0
    while count < n_trains:
        branch = k % 3 + 1
        cycle = k // 3
        t = cycle * ENTRY_CYCLE_S + (branch - 1) * ENTRY_OFFSET_S
        pair = branch == 1 and cycle % PAIR_EVERY == 0 and n_trains - count >= 2
        for j in range(2 if pair else 1):
            trains.append((f"E{branch}_{count:02d}", branch, t, 440 - 110 * j, pair))
            count += 1
        k += 1
    return trains


def write_circuit(
    out_dir,
    n_trains: int = 30,
    seed: int = 1,
    p_exit: float = 0.7,
    unsignalled_merges: bool = False,
) -> Path:
    """Write the circuit scenario into ``out_dir`` (created); returns the folder.
    ``unsignalled_merges``: the merge junctions M1..M3 are ``priority`` nodes, not rail
    signals (SUMO's right of way decides there: the loop has priority over the turnouts)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    write_network(out, unsignalled_merges)
    add = [HEAD, "<additional>\n"]
    for st, s in STATIONS.items():
        eid = next(e[0] for e in loop_edges() if e[5] == st)
        add.append(
            f'    <trainStop id="{st}" name="{STATION_NAMES[st]}" lane="{eid}_0" '
            f'startPos="5" endPos="345"/> <!-- loop s {s + 5:.0f}..{s + 345:.0f} m -->\n'
        )
    for i in "123":
        add.append(
            f'    <trainStop id="E{i}" name="{STATION_NAMES["E" + i]}" lane="en{i}_0_E{i}_0" '
            'startPos="100" endPos="440"/>\n'
        )
    lap = [("lp_rr", None)] + full_lap()
    add.append('    <route id="lap_exit" edges="lp_rr ex_0 ex_1"/>\n')
    add.append(f'    <route id="lap_more" edges="{" ".join(e for e, _ in lap)} ex_0 ex_1">\n')
    for _e, st in lap:
        if st:
            add.append(f'        <stop busStop="{st}" duration="{DWELL[st]}"/>\n')
    add.append("    </route>\n")
    add.append(
        '    <rerouter id="rr_exit" edges="lp_rr" vTypes="metro">\n'
        '        <interval begin="0" end="1e9">\n'
        f'            <routeProbReroute id="lap_exit" probability="{p_exit}"/>\n'
        f'            <routeProbReroute id="lap_more" probability="{1 - p_exit}"/>\n'
        "        </interval>\n    </rerouter>\n</additional>\n"
    )
    (out / "circuit.add.xml").write_text("".join(add))

    rou = [
        HEAD,
        "<routes>\n",
        f'    <vType id="metro" {VTYPE}/> <!-- rerouted at lp_rr -->\n',
        f'    <vType id="metro_vc" {VTYPE}/> <!-- convoy trains: same physics, not rerouted -->\n',
    ]
    routes = {}
    for vid, branch, depart, pos, convoy in timetable(n_trains):
        laps = CONVOY_LAPS if convoy else 0
        rid = f"E{branch}_{laps}lap"
        edges, stops = entry_route(branch, laps)
        if rid not in routes:
            routes[rid] = edges
            rou.append(f'    <route id="{rid}" edges="{" ".join(edges)}"/>\n')
        follower = convoy and pos < 440
        rou.append(
            f'    <vehicle id="{vid}" type="{"metro_vc" if convoy else "metro"}" route="{rid}" '
            f'depart="{depart:g}" departPos="{pos}" departSpeed="0" arrivalPos="max"'
            f"{' insertionChecks=' + chr(34) + 'none' + chr(34) if follower else ''}>\n"
        )
        for st in stops:
            rou.append(f'        <stop busStop="{st}" duration="{DWELL[st]}"/>\n')
        rou.append("    </vehicle>\n")
    (out / "circuit.rou.xml").write_text("".join(rou) + "</routes>\n")

    (out / "circuit.sumocfg").write_text(f"""{HEAD}<configuration>
    <input>
        <net-file value="circuit.net.xml"/>
        <route-files value="circuit.rou.xml"/>
        <additional-files value="circuit.add.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <step-length value="0.1"/>
    </time>
    <processing>
        <collision.action value="warn"/>
        <collision.check-junctions value="true"/>
        <collision.mingap-factor value="0"/>
    </processing>
    <random_number>
        <seed value="{seed}"/>
    </random_number>
    <report>
        <no-step-log value="true"/>
    </report>
</configuration>
""")
    pairs = [
        [a[0], b[0]]
        for a, b in zip(timetable(n_trains)[:-1], timetable(n_trains)[1:], strict=True)
        if a[4] and b[4] and a[2] == b[2] and a[1] == b[1] and a[3] == 440
    ]
    conv = ",\n".join(f'    ["{a}", "{b}"]' for a, b in pairs)
    (out / "vc.toml").write_text(f"""# vc_traci configuration of a circuit (tools/make_circuit.py).
sumocfg = "circuit.sumocfg"
step_length_s = 0.1
trajectory_every_s = 1.0

[controller]
d0_m = 10.0
eps_c_s = 5.0
formulation = "discrete"

[train]
mass_kg = 383000.0
length_m = 100.0

[convoys]
# Static pairs from E1 (vType metro_vc, not rerouted: a fixed route, {CONVOY_LAPS} extra lap(s)).
explicit = [
{conv}
]
""")
    (out / "gui-settings.xml").write_text(
        '<viewsettings>\n    <scheme name="vc_traci">\n'
        '        <vehicles vehicleMode="0" vehicleQuality="2" vehicle_minSize="1"/>\n'
        '        <additionals addName_show="true" addName_size="40"/>\n'
        "    </scheme>\n</viewsettings>\n"
    )
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out")
    p.add_argument("--trains", type=int, default=30)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--p-exit", type=float, default=0.7)
    p.add_argument(
        "--unsignalled-merges", action="store_true", help="merge junctions without rail signals"
    )
    a = p.parse_args(argv)
    write_circuit(a.out, a.trains, a.seed, a.p_exit, a.unsignalled_merges)
    return 0


if __name__ == "__main__":
    sys.exit(main())
