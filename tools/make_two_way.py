"""Write a two-track metro line whose trains turn back in a tail track (pocket) at each end.

``python tools/make_two_way.py DIR [--stations N] [--spacing M] [--pocket M] [--groups 1 3 2]
[--headway S] [--trips K] [--policy train|convoy] [--dynamic]`` writes a network, routes and a
``vc.toml``. Eastbound trains run on the track at y = 0, westbound ones on the track at
y = 20; beyond each terminal a bidirectional pocket (edges ``pE``/``-pE`` east, ``pW``/``-pW``
west) is joined to both tracks, so a train runs into it, stops at its end, reverses and leaves
on the other track. Every station has a platform a direction (``S01_E``, ``S01_W``); a rail
signal protects each station, each pocket entry and exit. Groups of trains (convoys
``cNN.k``) depart from the west end every ``--headway`` s, each train runs ``--trips``
round trips (east, turn back, west, turn back) and leaves the network at the west end.
Used by ``tests/test_sumo_turnbacks.py``.

    W pocket            west track (y = 20)                E pocket
    -pW/pW == JW ---< ... S02_W ... S01_W ... >--- JE == pE/-pE
                 \\--> ... S01_E ... S02_E ... --/
                        east track (y = 0)
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from make_merge import HEAD, LINE_SPEED, VTYPE  # noqa: E402  (the same metro vType)

TURNOUT_SPEED = 11.11  # crossovers and pockets [m/s]
TRACK_GAP_M = 20.0
SCISSORS_M = 100.0  # a scissors crossover's length [m]
LAYOVER_LEAD_S = 150.0  # from leaving S01_W to leaving S01_E: the west turnback and a dwell


def _track(name: str, points: list[tuple[float, str, str]], zones) -> tuple[list, list, dict]:
    """Nodes and edges of one main track through ``points`` (x, node id, node type) in
    driving order, its first and last edges at turnout speed, those inside a zone (x0, x1,
    speed) at its speed; returns (nodes, edges, the edge that ends at each node)."""
    nodes = [(n, x, k) for x, n, k in points]
    edges, ends_at = [], {}
    for i in range(len(points) - 1):
        (xa, a, _), (xb, b, _) = points[i], points[i + 1]
        speed = LINE_SPEED
        for x0, x1, v in zones:
            if min(x0, x1) - 1e-6 <= min(xa, xb) and max(xa, xb) <= max(x0, x1) + 1e-6:
                speed = min(speed, v)
        if i == 0 or i == len(points) - 2:
            speed = TURNOUT_SPEED
        edge = f"{name}{i:02d}"
        edges.append((edge, a, b, speed))
        ends_at[b] = edge
    return nodes, edges, ends_at


def _scissors(end: str, x_m: float, sign: int, y_in: float, y_out: float, pocket_m: float):
    """A scissors crossover and two terminal platform tracks beyond it, at the ``end`` ("E",
    "W") where the main tracks end at ``x_m``, the line running on towards ``sign``: trains
    come in on the track at ``y_in`` and leave on the one at ``y_out``. Returns nodes, edges
    and, per platform track (``p{end}1`` on the incoming side, ``p{end}2``), its route from
    the last incoming edge's end to the first outgoing edge's start. (A diamond at its
    middle, a signal at its entry and at each platform track's exit.)"""
    a_in, a_out, c = f"J{end}i", f"J{end}o", f"J{end}c"
    b_in, b_out = f"B{end}1", f"B{end}2"
    x_b = x_m + sign * SCISSORS_M
    nodes = [
        (b_in, x_b, y_in, "rail_signal"),
        (b_out, x_b, y_out, "rail_signal"),
        (c, x_m + sign * SCISSORS_M / 2, (y_in + y_out) / 2, "priority"),
        (f"P{end}1", x_b + sign * pocket_m, y_in, "dead_end"),
        (f"P{end}2", x_b + sign * pocket_m, y_out, "dead_end"),
    ]
    v = TURNOUT_SPEED
    x = f"x{end}"
    edges = [
        (f"{x}_in", a_in, b_in, v),  # straight on into platform track 1
        (f"{x}_out", b_out, a_out, v),  # straight out of platform track 2
        (f"{x}_ic", a_in, c, v),  # across into platform track 2
        (f"{x}_co", c, b_out, v),
        (f"{x}_bc", b_in, c, v),  # across out of platform track 1
        (f"{x}_ca", c, a_out, v),
        (f"p{end}1", b_in, f"P{end}1", v),
        (f"-p{end}1", f"P{end}1", b_in, v),
        (f"p{end}2", b_out, f"P{end}2", v),
        (f"-p{end}2", f"P{end}2", b_out, v),
    ]
    routes = {
        f"p{end}1": [f"{x}_in", f"p{end}1", f"-p{end}1", f"{x}_bc", f"{x}_ca"],
        f"p{end}2": [f"{x}_ic", f"{x}_co", f"p{end}2", f"-p{end}2", f"{x}_out"],
    }
    return nodes, edges, routes


def _network(
    station_x,
    length_m: float,
    pocket_m: float,
    platform_m: float,
    zones=(),
    crossover_m=100.0,
    scissors: bool = False,
):
    """Nodes (id, x, y, type), edges (id, from, to, speed) and platforms (stop id, edge,
    station name) of the line: a station node (its exit signal) at each platform's far end, a
    block signal halfway to the next station, nodes where a speed zone begins and ends; with
    ``scissors``, the routes through each end's scissors (``_scissors``)."""
    n = len(station_x)
    y_w = TRACK_GAP_M
    # Each main track begins and ends 100 m from its crossover to the pocket (a signal), or
    # at its scissors (the main tracks' own nodes there).
    jw_e, jw_w, je_e, je_w = ("JWo", "JWi", "JEi", "JEo") if scissors else ("JW",) * 2 + ("JE",) * 2
    east = [(-crossover_m, jw_e, "rail_signal"), (0.0, "eh", "rail_signal")]
    west = [(length_m + crossover_m, je_w, "rail_signal"), (length_m, "wh", "rail_signal")]
    w_station = [x - platform_m - 20.0 for x in station_x]  # westbound platform ends
    reach = platform_m + 30.0  # a platform's edge: the platform, 10 m to its signal, 20 m run-in
    for k, x in enumerate(station_x):
        # A block signal halfway to the next station, but never on the next platform's edge.
        # (After the last station: the end of the main track, at length_m and at 0.)
        b_east = (
            min((x + station_x[k + 1]) / 2, station_x[k + 1] - reach) if k + 1 < n else length_m
        )
        b_west = max((w_station[k] + w_station[k - 1]) / 2, w_station[k - 1] + reach) if k else 0.0
        east += [(x, f"e{k}s", "rail_signal"), (b_east, f"e{k}b", "rail_signal")]
        west += [(w_station[k], f"w{k}s", "rail_signal"), (b_west, f"w{k}b", "rail_signal")]
    for i, (x0, x1, _) in enumerate(zones):
        east += [(x0, f"ez{i}a", "priority"), (x1, f"ez{i}b", "priority")]
        west += [(x0, f"wz{i}a", "priority"), (x1, f"wz{i}b", "priority")]
    east = sorted(east) + [(length_m + crossover_m, je_e, "")]
    west = sorted(west, reverse=True) + [(-crossover_m, jw_w, "")]
    e_nodes, e_edges, e_end = _track("e", east, zones)
    w_nodes, w_edges, w_end = _track("w", west, zones)
    ends = {"JW", "JE", "JWo", "JWi", "JEi", "JEo"}
    nodes = [(i, x, 0.0, k) for i, x, k in e_nodes if i not in ends]
    nodes += [(i, x, y_w, k) for i, x, k in w_nodes if i not in ends]
    routes = {}
    if scissors:
        nodes += [
            ("JEi", length_m + crossover_m, 0.0, "rail_signal"),
            ("JEo", length_m + crossover_m, y_w, "priority"),
            ("JWi", -crossover_m, y_w, "rail_signal"),
            ("JWo", -crossover_m, 0.0, "priority"),
        ]
        edges = []
        for end, x, sign, y_in, y_out in (
            ("E", length_m + crossover_m, 1, 0.0, y_w),
            ("W", -crossover_m, -1, y_w, 0.0),
        ):
            more_nodes, more_edges, more_routes = _scissors(end, x, sign, y_in, y_out, pocket_m)
            nodes, edges = nodes + more_nodes, edges + more_edges
            routes.update(more_routes)
    else:
        nodes += [
            ("JW", -crossover_m, y_w / 2, "rail_signal"),
            ("PW", -crossover_m - pocket_m, y_w / 2, "dead_end"),
            ("JE", length_m + crossover_m, y_w / 2, "rail_signal"),
            ("PE", length_m + crossover_m + pocket_m, y_w / 2, "dead_end"),
        ]
        edges = [
            ("pE", "JE", "PE", TURNOUT_SPEED),
            ("-pE", "PE", "JE", TURNOUT_SPEED),
            ("pW", "JW", "PW", TURNOUT_SPEED),
            ("-pW", "PW", "JW", TURNOUT_SPEED),
        ]
        routes = {"pE": ["pE", "-pE"], "pW": ["pW", "-pW"]}
    edges += e_edges + w_edges
    platforms = [(f"S{k + 1:02d}_E", e_end[f"e{k}s"], f"S{k + 1:02d}") for k in range(n)]
    platforms += [(f"S{k + 1:02d}_W", w_end[f"w{k}s"], f"S{k + 1:02d}") for k in range(n)]
    return nodes, edges, platforms, e_edges, w_edges, routes


def write_two_way(
    out_dir,
    stations: int = 5,
    spacing_m: float = 1000.0,
    pocket_m: float = 450.0,
    groups: tuple[int, ...] = (1, 2, 3),
    headway_s: float = 360.0,
    trips: int = 2,
    dwell_s: float = 30.0,
    policy: str = "train",
    dynamic: bool = False,
    end_s: float | None = None,
    station_x: list[float] | None = None,
    zones: tuple = (),
    cycle_s: float | None = None,
    name: str = "line",
    dwells_s: list[float] | None = None,
    names: list[str] | None = None,
    crossover_m: float = 100.0,
    terminal_platforms: bool = False,
    scissors: bool = False,
    terminal_dwell_s: float | None = None,
) -> Path:
    """The line in ``out_dir``; returns it. ``station_x``: the eastbound platforms' far ends
    [m] (default: one every ``spacing_m``, from spacing_m / 2); ``zones``: (x0, x1, speed
    [m/s]) stretches slower than the line; ``cycle_s``: a timetabled round trip, each trip's
    departure from S01_W held to ``LAYOVER_LEAD_S`` before the group's start + its next
    trip * cycle_s (SUMO ``until``), so that it leaves S01_E on time; ``name``:
    the files' stem; ``dwells_s``: the dwell at each station [s] (both directions; default
    ``dwell_s`` everywhere); ``names``: the stations' names; ``crossover_m``: the track from
    each main track's end to its pocket [m]; ``terminal_platforms``: each pocket is a
    terminal's platform too (``T_E`` on ``pE``, ``T_W`` on ``pW``, ending 10 m before the
    buffer): a platform turnback, a stop where the train reverses, reached from one main
    track and left to the other over the crossover; ``scissors``: instead, each end has two
    terminal platform tracks beyond a scissors crossover (``pE1`` straight on from the
    incoming track, ``pE2`` across it; ``T_E1``, ``T_E2``), used in turn: by group, by
    train under ``dynamic``;
    ``terminal_dwell_s``: the dwell at a terminal platform (default ``dwell_s``). Each
    group departs standing at S01_E, fronts
    110 m apart. A layout it cannot draw (platforms that do not fit between stations, static
    convoys without a group of two) raises ValueError."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    # Each platform holds the longest group (station_policy "convoy": a convoy stops as one).
    platform_m = 110.0 * max(groups) + 10.0
    if station_x is None:
        station_x = [(k + 0.5) * spacing_m for k in range(stations)]
    length_m = (
        station_x[-1] + (station_x[-1] - station_x[-2]) / 2
        if len(station_x) > 1
        else (station_x[0] * 2)
    )
    gaps = np.diff([0.0, *station_x])
    if (gaps < platform_m + 30.0).any():
        raise ValueError(
            f"stations {list(station_x)} m: each platform ({platform_m:g} m, for the longest "
            f"group) needs {platform_m + 30.0:g} m of track to the station before it"
        )
    if not dynamic and max(groups) < 2:
        raise ValueError("static convoys need a group of 2 trains or more (or dynamic=True)")
    nodes, edges, platforms, e_edges, w_edges, turns = _network(
        station_x, length_m, pocket_m, platform_m, zones, crossover_m, scissors
    )
    (out / f"{name}.nod.xml").write_text(
        HEAD
        + "<nodes>\n"
        + "".join(f'    <node id="{n}" x="{x:g}" y="{y:g}" type="{k}"/>\n' for n, x, y, k in nodes)
        + "</nodes>\n"
    )
    (out / f"{name}.edg.xml").write_text(
        HEAD
        + "<edges>\n"
        + "".join(
            f'    <edge id="{e}" from="{a}" to="{b}" numLanes="1" speed="{v}" allow="subway" '
            'spreadType="center"/>\n'
            for e, a, b, v in edges
        )
        + "</edges>\n"
    )
    # Only the turnback moves at the junctions: into the pocket, back at its end (SUMO
    # reverses a train along a turn-around between bidi edges), and out of it.
    # Each turnback's moves, from the main track in to the other main track out.
    links = []
    for turn, (last_in, first_out) in zip(
        sorted(turns), [(e_edges[-1][0], "w00"), (e_edges[-1][0], "w00"),
                        (w_edges[-1][0], "e00"), (w_edges[-1][0], "e00")]
        if scissors else [(e_edges[-1][0], "w00"), (w_edges[-1][0], "e00")], strict=True,
    ):  # fmt: skip
        path = [last_in, *turns[turn], first_out]
        links += list(zip(path[:-1], path[1:], strict=True))
    # Into a scissors' platform track the route is set from the scissors' entry signal: the
    # platform's exit signal does not control the way in (uncontrolled), or a train would
    # be let onto the scissors to wait there for the platform, fouling its diamond.
    into = {(a, b) for a, b in links if scissors and b in ("pE1", "pE2", "pW1", "pW2")}
    (out / f"{name}.con.xml").write_text(
        HEAD
        + "<connections>\n"
        + "".join(
            f'    <connection from="{a}" to="{b}"'
            + (' fromLane="0" toLane="0" uncontrolled="true"' if (a, b) in into else "")
            + "/>\n"
            for a, b in dict.fromkeys(links)
        )
        + "</connections>\n"
    )
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from vc_traci.sumo.platforms import BUILD_OPTIONS, netconvert

    # The pockets' reversal needs their turn-arounds (no other edge has a reverse).
    options = dict(zip(BUILD_OPTIONS[::2], BUILD_OPTIONS[1::2], strict=True))
    options["--no-turnarounds"] = "false"
    netconvert(
        [
            "--node-files", f"{name}.nod.xml", "--edge-files", f"{name}.edg.xml",
            "--connection-files", f"{name}.con.xml", "--output-file", f"{name}.net.xml",
            *[x for kv in options.items() for x in kv],
        ],
        out,
    )  # fmt: skip
    east_edges = [e for e, _, _, _ in e_edges]
    west_edges = [e for e, _, _, _ in w_edges]
    import sumolib

    net = sumolib.net.readNet(str(out / f"{name}.net.xml"))
    lengths = {e.getID(): e.getLength() for e in net.getEdges()}
    add = []
    for sid, edge, station in platforms:
        edge_m = lengths[edge]
        if names:
            station = names[int(sid[1:3]) - 1]
        add.append(
            f'    <trainStop id="{sid}" name="{station}" lane="{edge}_0" '
            f'startPos="{edge_m - 10 - platform_m:g}" endPos="{edge_m - 10:g}"/>\n'
        )
    terminal_platforms = terminal_platforms or scissors
    pockets = ["pE1", "pE2", "pW1", "pW2"] if scissors else ["pE", "pW"]
    if terminal_platforms:
        # (netconvert's junction shapes take 1-3 m off each pocket: its track, not pocket_m.)
        track_m = min(lengths[p] for p in pockets)
        if track_m < platform_m + 10.0:
            raise ValueError(
                f"pocket {pocket_m:g} m (a {track_m:g} m track): a terminal platform "
                f"({platform_m:g} m, for the longest group) and 10 m to the buffer need "
                f"{platform_m + 10:g} m of track"
            )
        for edge in pockets:
            sid = "T_" + edge[1:]
            end_m = lengths[edge] - 10
            add.append(
                f'    <trainStop id="{sid}" name="{sid}" lane="{edge}_0" '
                f'startPos="{end_m - platform_m:g}" endPos="{end_m:g}"/>\n'
            )
    (out / f"{name}.add.xml").write_text(HEAD + "<additional>\n" + "".join(add) + "</additional>\n")
    east_stops = [s for s, _, _ in platforms if s.endswith("_E")]
    west_stops = [s for s, _, _ in platforms if s.endswith("_W")][::-1]
    dwells_s = dwells_s or [dwell_s] * len(station_x)
    dwell = {sid: dwells_s[int(sid[1:3]) - 1] for sid, _, _ in platforms}
    dwell.update({"T_" + p[1:]: terminal_dwell_s or dwell_s for p in pockets})
    first = platforms[0][1]  # the edge of S01_E: groups depart standing at its platform
    vehicles, convoys = [], []
    for g, size in enumerate(groups):
        t0 = g * headway_s

        def _until(sid: str, trip: int, t0=t0) -> str:
            # The layover is at the last westbound platform (S01_W), on the other track
            # than the one the groups enter on: a train held there never stands where a
            # group is inserted.
            if cycle_s is None or sid != west_stops[-1]:
                return ""
            return f' until="{t0 + (trip + 1) * cycle_s - LAYOVER_LEAD_S:g}"'

        members = []
        for k in range(size):
            vid = f"c{g:02d}.{k}"
            members.append(vid)
            pos = lengths[first] - 10 - 110 * k
            # Its turnbacks. A scissors' two platform tracks are used in turn: by group
            # (a static convoy's trains share one route), by train under dynamic coupling.
            side = (g + (k if dynamic else 0)) % 2
            east_turn, west_turn = (pockets[side], pockets[2 + side]) if scissors else pockets
            round_trip = east_edges + turns[east_turn] + west_edges + turns[west_turn]
            # A trip's calls: out, the east terminal, back, the west terminal (not after
            # the last trip: its route ends on the west main track).
            t_east, t_west = "T_" + east_turn[1:], "T_" + west_turn[1:]
            calls = [
                [*east_stops, *([t_east] if terminal_platforms else [])]
                + [*west_stops, *([t_west] if terminal_platforms and trip + 1 < trips else [])]
                for trip in range(trips)
            ]
            # From S01_E's edge; the last trip ends on the west main track.
            route = (round_trip * trips)[round_trip.index(first) : -len(turns[west_turn])]
            body = "".join(
                f'        <stop busStop="{s}" duration="{dwell[s]:g}"{_until(s, trip)}/>\n'
                for trip in range(trips)
                for s in calls[trip]
            )
            vehicles.append(
                f'    <vehicle id="{vid}" type="metro" depart="{t0:g}" departPos="{pos:g}" '
                f'departSpeed="0" arrivalPos="max" insertionChecks="none">\n'
                f'        <route edges="{" ".join(route)}"/>\n{body}    </vehicle>\n'
            )
        convoys.append(members)
    (out / f"{name}.rou.xml").write_text(
        HEAD + "<routes>\n    " + VTYPE + "\n" + "".join(vehicles) + "</routes>\n"
    )
    end = end_s if end_s is not None else len(groups) * headway_s + trips * 1800.0
    (out / f"{name}.sumocfg").write_text(
        HEAD
        + "<configuration>\n"
        + f'    <input><net-file value="{name}.net.xml"/><route-files value="{name}.rou.xml"/>'
        + f'<additional-files value="{name}.add.xml"/></input>\n'
        + f'    <time><begin value="0"/><end value="{end:g}"/><step-length value="0.1"/></time>\n'
        + '    <processing><collision.action value="warn"/>'
        + '<collision.check-junctions value="true"/>'
        + '<collision.mingap-factor value="0"/></processing>\n'
        + '    <report><no-step-log value="true"/></report>\n'
        + "</configuration>\n"
    )
    coupling = f'[coupling]\nturnback = "{policy}"\n' + ('mode = "dynamic"\n' if dynamic else "")
    explicit = ", ".join("[" + ", ".join(f'"{v}"' for v in m) + "]" for m in convoys if len(m) > 1)
    convoy_table = "" if dynamic else f"\n[convoys]\nexplicit = [{explicit}]\n"
    (out / "vc.toml").write_text(
        f'sumocfg = "{name}.sumocfg"\nstep_length_s = 0.1\n\n'
        '[controller]\nd0_m = 10.0\neps_c_s = 5.0\nformulation = "discrete"\n\n'
        "[train]\nmass_kg = 383000.0\nlength_m = 100.0\n\n" + coupling + convoy_table
    )
    return out


# The flagship (sumo_scenarios/metro_line): the one-way study's 12 stations (platform far
# ends [m]), its dwells [s] and its 60 km/h curve, on two tracks with a pocket at each end.
METRO_STATIONS_M = [440, 1440, 2640, 3300, 4700, 5750, 7350, 8150, 9450, 10150, 11600, 12700]
METRO_DWELLS_S = [30, 25, 35, 28, 40, 32, 27, 38, 25, 33, 30, 40]
METRO_CURVE = (6178.0, 6678.0, 16.67)
METRO_NAMES = [
    "Westpark", "Mill Street", "Cathedral", "Market Square", "Central", "University",
    "Riverside", "Harbour Gate", "Old Town", "Stadium", "Airport Road", "East Terminal",
]  # fmt: skip


def write_metro_line(
    out_dir,
    groups: int = 10,
    headway_s: float = 300.0,
    trips: int = 2,
    cycle_s: float | None = None,
    end_s: float | None = None,
) -> Path:
    """The two-direction flagship: ``groups`` convoys of 3 every ``headway_s``, each running
    ``trips`` round trips, every trip's departure from the west end timetabled ``cycle_s`` after
    the last (default ``groups * headway_s``: the fleet circulates at the headway)."""
    out = write_two_way(
        out_dir, pocket_m=450.0, groups=(3,) * groups, headway_s=headway_s, trips=trips,
        station_x=[float(x) for x in METRO_STATIONS_M], zones=(METRO_CURVE,),
        cycle_s=cycle_s if cycle_s is not None else groups * headway_s, end_s=end_s,
        name="metro", dwells_s=[float(d) for d in METRO_DWELLS_S], names=METRO_NAMES,
    )  # fmt: skip
    end = (out / "metro.sumocfg").read_text().split('<end value="')[1].split('"')[0]
    (out / "metro.sumocfg").write_text(METRO_SUMOCFG.replace("END", end))
    (out / "vc.toml").write_text(METRO_VC_TOML)
    return out


METRO_VC_TOML = """\
# vc_traci configuration of the metro_line scenario (units SI; every key: docs/configuration.md).
sumocfg = "metro.sumocfg"
step_length_s = 0.1          # SUMO step and control period [s]
trajectory_every_s = 1.0     # sampling of trajectory.csv [s]

[controller]                 # paper, Section IV
d0_m = 10.0                  # standstill margin [m]
eps_c_s = 5.0                # convergence time [s]
formulation = "discrete"     # RBD kept at every step (docs/safety.md); "paper": HOCBF (18)/(21)

[train]                      # follower physics = Table I (the vType metro in metro.rou.xml matches)
mass_kg = 383000.0
length_m = 100.0

[coupling]
# At each terminal the convoy turns back as one: it runs into the pocket beyond the platform
# (450 m: it holds the convoy), stands, reverses, and leaves in reversed order, the last train
# in leading. "train": each train turns back on its own and the convoy forms again after it.
turnback = "convoy"

[convoys]
# cNN.k: convoy NN, position k (0 = leader)
id_pattern = '^(?P<convoy>c\\d+)\\.(?P<position>\\d+)$'

[[t2t.delays]]               # one 0.4 s delay episode on link c03.0 -> c03.1, as in the paper
follower = "c03.1"
start_s = 950.0
tau_s = 0.4
end_s = 1020.0
"""

METRO_SUMOCFG = """\
<?xml version="1.0" encoding="UTF-8"?>
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" \
xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">
    <input>
        <net-file value="metro.net.xml"/>
        <route-files value="metro.rou.xml"/>
        <additional-files value="metro.add.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="END"/>
        <step-length value="0.1"/>
    </time>
    <processing>
        <!-- the Rail model needs the default semi-implicit Euler update: no ballistic -->
        <collision.action value="warn"/>
        <collision.check-junctions value="true"/>
        <!-- only physical overlap counts (convoy followers stand exactly minGap 10 m apart) -->
        <collision.mingap-factor value="0"/>
    </processing>
    <report>
        <no-step-log value="true"/>
        <duration-log.statistics value="true"/>
    </report>
</configuration>
"""


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dir")
    p.add_argument("--stations", type=int, default=5)
    p.add_argument("--spacing", type=float, default=1000.0)
    p.add_argument("--pocket", type=float, default=450.0)
    p.add_argument("--groups", type=int, nargs="+", default=[1, 2, 3])
    p.add_argument("--headway", type=float, default=360.0)
    p.add_argument("--trips", type=int, default=2)
    p.add_argument("--policy", default="train")
    p.add_argument("--dynamic", action="store_true")
    p.add_argument("--crossover", type=float, default=100.0)
    p.add_argument("--terminal-platforms", action="store_true")
    p.add_argument("--scissors", action="store_true", help="two terminal platforms an end")
    p.add_argument(
        "--metro-line", action="store_true", help="the flagship, sumo_scenarios/metro_line"
    )
    a = p.parse_args(argv)
    if a.metro_line:
        print(write_metro_line(a.dir, groups=9, headway_s=300.0, trips=2, end_s=8700.0))
        return 0
    print(
        write_two_way(
            a.dir, a.stations, a.spacing, a.pocket, tuple(a.groups), a.headway, a.trips,
            policy=a.policy, dynamic=a.dynamic, crossover_m=a.crossover,
            terminal_platforms=a.terminal_platforms, scissors=a.scissors,
        )
    )  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
