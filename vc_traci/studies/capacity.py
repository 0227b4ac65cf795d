"""Saturated scenarios built from a scenario, and one run of them per process.

Saturation: ``n_convoys`` convoys (their trains copied from the scenario's first convoy) all wait
at the origin from t = 0; SUMO inserts each as soon as the mode allows (non-eager insertion
keeps a convoy's followers queued behind their leader). The line then runs at its capacity, and
trains/h and headways are measured at every station.

Modes:
- ``fixed_block``: every train independent, SUMO's Rail model and fixed-block signals;
- ``moving_block``: the same with ``--railsignal-moving-block`` (SUMO's standard rail following);
- ``virtual_coupling``: convoys under the HOCBF controller; convoys are separated by the
  line's fixed-block signals (``vc_signalling="moving_block"``: by SUMO's moving block). Within a
  convoy only the HOCBF spacing applies (followers run under speed mode 0).

Fixed block is the default between convoys because SUMO's moving-block insertion may put a new
convoy's leader into the gap in front of a previous convoy's follower still standing at the
origin (a follower with stale T2T data keeps still under (12)), and its own followers, inserted
without checks, then overlap that train.
"""

from __future__ import annotations

import copy
import json
import math
import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from .. import atomic
from ..config import Scenario, load_scenario, read_bidi_edges, read_sumocfg
from ..errors import ConfigError
from .isolation import exit_with_parent, run_json_child

MODES = ("fixed_block", "moving_block", "virtual_coupling")
STATION_POLICIES = ("convoy", "sequential")
MOVING_BLOCK_ARGS = ["--railsignal-moving-block", "true"]
PLATFORM_RULES = ("train", "convoy", "as_is")
PLATFORM_MARGIN_M = 10.0  # platform length beyond the train (or convoy) it is built for
SIGNALLING = ("fixed_block", "moving_block")


def station_policy_for(platforms: str, convoy_size: int) -> str:
    """The VC station policy that goes with a platform rule: convoy-long platforms hold a
    convoy for one dwell (``convoy``), train-long ones one train at a time (``sequential``)."""
    return "convoy" if platforms == "convoy" and convoy_size > 1 else "sequential"


def sumo_signalling_args(mode: str, vc_signalling: str = "fixed_block") -> list[str]:
    """SUMO options for a mode; VC convoys run between the signals of ``vc_signalling``."""
    if vc_signalling not in SIGNALLING:
        raise ConfigError("vc_signalling", f"must be one of {SIGNALLING}, got {vc_signalling!r}")
    moving = mode == "moving_block" or (
        mode == "virtual_coupling" and vc_signalling == "moving_block"
    )
    return list(MOVING_BLOCK_ARGS) if moving else []


DELAY_EPISODE_S = 60.0
DELAY_PERIOD_S = 300.0


def _route_elements(scenario: Scenario):
    files = read_sumocfg(scenario.sumocfg, str(scenario.config_file))
    roots = [ET.parse(p).getroot() for p in files["route-files"]]
    vehicles = {v.get("id"): v for r in roots for v in r.iter("vehicle")}
    shared = [e for r in roots for e in r if e.tag in ("vType", "route", "vTypeDistribution")]
    return files, vehicles, shared


def _one_turnback(
    templates: list[list], routes: ET.Element, bidi: dict, stop_edges: dict[str, str]
) -> list[str]:
    """Cut each template's routes after their first turnback: the saturated copies run out,
    turn back once (an edge followed by its bidi twin) and run back, leaving the network
    before their next reversal. A line that circulates is measured over both directions and
    that turnback; stops beyond the cut are dropped and an absolute ``until`` (a layover of
    the timetable) is removed, as every saturated copy starts at t = 0. Returns the edges
    each template turns back on (empty for a line run one way)."""
    turned = []
    for template in templates:
        for v in template:
            route = v.find("route")
            source = route
            if route is None:  # a route given by id
                source = next(
                    (r for r in routes.iter("route") if r.get("id") == v.get("route")), None
                )
            edges = source.get("edges", "").split() if source is not None else []
            turns = [
                i for i in range(len(edges) - 1) if bidi.get(edges[i], ("",))[0] == edges[i + 1]
            ]
            if not turns:
                continue
            if route is None:  # a route given by id: cut an own copy of it
                route = ET.Element("route")
                v.insert(0, route)
                v.attrib.pop("route", None)
            turned.append(edges[turns[0]])
            end = turns[1] if len(turns) > 1 else len(edges)
            route.set("edges", " ".join(edges[:end]))
            kept = _stops_on(v, edges[:end], stop_edges)
            for stop in v.findall("stop"):
                if stop not in kept:
                    v.remove(stop)
                else:
                    stop.attrib.pop("until", None)
    return turned


def _stops_on(vehicle: ET.Element, edges: list[str], stop_edges: dict[str, str]) -> list:
    """The vehicle's stops that fall on ``edges``, matched in order as SUMO matches them:
    each stop on the first route edge at or after the previous stop's that carries it (a
    stop by lane gives its edge; by stopping place, the place's lane)."""
    kept, i = [], 0
    for stop in vehicle.findall("stop"):
        place = stop.get("busStop") or stop.get("trainStop")
        edge = stop_edges.get(place) if place else (stop.get("lane") or "").rpartition("_")[0]
        while i < len(edges) and edges[i] != edge:
            i += 1
        if i == len(edges):
            break
        kept.append(stop)
    return kept


def write_saturated_scenario(
    scenario: Scenario,
    out_dir: Path,
    mode: str,
    n_convoys: int,
    convoy_size: int | None = None,
    duration_s: float = 3600.0,
    controller_overrides: dict | None = None,
    delays_tau_s: float | None = None,
    headway_s: float | None = None,
    platforms: str | None = None,
) -> Path:
    """Write a scenario folder with a saturated demand for ``mode``; return the folder.

    ``platforms`` sets every platform's length so that all modes share one infrastructure
    (:func:`platform_length_m`): ``"train"`` one train long, ``"convoy"`` one convoy long (the
    station's track is lengthened upstream where the platform does not fit on its lane);
    None or ``"as_is"`` keeps the scenario's trainStops.

    ``headway_s`` instead releases one convoy every ``headway_s`` (a timetable, not
    saturation). ``delays_tau_s`` gives every link recurring delay episodes (9) of tau: each
    ``DELAY_EPISODE_S`` long, one every ``DELAY_PERIOD_S``, staggered across links. (A delay
    for the whole run would keep a stopped follower cruising at 0 m/s under (12) for ever.)
    """
    if mode not in MODES:
        raise ConfigError("mode", f"must be one of {MODES}, got {mode!r}")
    if n_convoys < 1:
        raise ConfigError("n_convoys", f"must be >= 1, got {n_convoys}")
    files, vehicles, shared = _route_elements(scenario)
    routes_root = _routes_root(files)
    templates = origin_templates(scenario, vehicles, routes_root)
    turnbacks = _one_turnback(
        templates, routes_root, read_bidi_edges(files["net-file"][0]), _stop_edges(files)
    )
    for v in (v for t in templates for v in t):
        for stop in v.findall("stop"):
            if stop.get("duration") is None and (stop.get("until") or stop.get("ends")):
                where = stop.get("busStop") or stop.get("trainStop") or stop.get("lane")
                raise ConfigError(
                    f"vehicle[{v.get('id')!r}].stop[{where!r}]",
                    "has until/ends but no duration: the saturated copies all start at t = 0, "
                    "so an absolute time would have passed and the dwell vanish; give the stop "
                    "a duration",
                    str(files["route-files"][0]),
                )
    size = convoy_size or len(templates[0])
    if size < 1:
        raise ConfigError("convoy_size", f"must be >= 1, got {size}")
    if platforms not in PLATFORM_RULES + (None,):
        raise ConfigError("platforms", f"must be one of {PLATFORM_RULES}, got {platforms!r}")
    d0_m = float((controller_overrides or {}).get("d0_m", scenario.controller.d0_m))

    def _train(template, k):
        return template[min(k, len(template) - 1)]

    # Per origin: its trains' lengths (each its own vType's) and the fronts of a convoy
    # standing d0 apart behind the leader's departPos.
    lengths = [
        [scenario.train_for(_train(t, k).get("type", "")).length_m for k in range(size)]
        for t in templates
    ]
    fronts = []
    for t, ls in zip(templates, lengths, strict=True):
        lead_pos = _lead_depart_pos(t[0], files)
        fronts.append([lead_pos - sum(ls[:k]) - k * d0_m for k in range(size)])

    out_dir.mkdir(parents=True, exist_ok=True)
    root = ET.Element("routes")
    for e in shared:
        root.append(copy.deepcopy(e))
    convoys = []
    for c in range(n_convoys):
        o = c % len(templates)  # the origins take turns
        template = templates[o]
        ids = []
        for k in range(size):
            v = copy.deepcopy(_train(template, k))
            vid = f"sat{c:03d}.{k}"
            v.set("id", vid)
            v.set("depart", repr(c * headway_s) if headway_s else "0")
            v.set("departSpeed", "0")
            if mode == "virtual_coupling":
                v.set("departPos", repr(fronts[o][k]))
                if k:
                    v.set("insertionChecks", "none")
                else:  # a leader waits until SUMO's checks let it in (whatever its template)
                    v.attrib.pop("insertionChecks", None)
            else:
                # Independent trains: each departs from the platform end once its block is free.
                v.set("departPos", repr(fronts[o][0]))
                v.attrib.pop("insertionChecks", None)
            root.append(v)
            ids.append(vid)
        convoys.append(ids)
    ET.indent(root)
    atomic.write_text(out_dir / "saturated.rou.xml", ET.tostring(root, encoding="unicode"))
    for key in ("net-file", "additional-files"):
        for p in files[key]:
            shutil.copy2(p, out_dir / p.name)
    # One infrastructure for all modes: every platform of every origin's route as long as
    # the longest convoy (or train) needs.
    need = max(platform_length_m(ls, d0_m, platforms or "train") for ls in lengths)
    for template, front in zip(templates, fronts, strict=True):
        shift_m = 0.0  # the first edge grows at its start when its platform is lengthened
        if platforms in ("train", "convoy"):
            shift_m = set_platform_lengths(out_dir, files, template[0], need, root)
        if mode == "virtual_coupling" and front[-1] + shift_m < 0:
            # The convoy waits at the origin longer than the track behind its leader: extend
            # the first edge upstream (a siding before the first station; the line is as is).
            shift_m += extend_origin(out_dir, files, template[0], root, 1.0 - front[-1] - shift_m)
        if mode == "virtual_coupling" and front[-1] + shift_m < 0:  # SUMO: from the lane's end
            raise ConfigError(
                "convoy_size",
                f"{size} trains {d0_m:g} m apart do not fit behind the leader's departPos "
                f"{front[0] + shift_m:g} m (the last would start at {front[-1] + shift_m:g} m)",
            )
    adds = ",".join(p.name for p in files["additional-files"])
    cfg = (
        f'<configuration><input><net-file value="{files["net-file"][0].name}"/>'
        f'<route-files value="saturated.rou.xml"/>'
        + (f'<additional-files value="{adds}"/>' if adds else "")
        + f'</input><time><begin value="0"/><end value="{duration_s}"/></time>'
        '<processing><collision.action value="warn"/>'
        '<collision.check-junctions value="true"/>'
        '<collision.mingap-factor value="0"/></processing>'
        '<report><no-step-log value="true"/></report></configuration>'
    )
    atomic.write_text(out_dir / "saturated.sumocfg", cfg)
    ctrl = {**_controller_table(scenario), **(controller_overrides or {})}
    # Independent trains dwell one by one whatever the platform (the policy is VC's).
    policy = scenario.station_policy if mode == "virtual_coupling" else "sequential"
    lines = [
        'sumocfg = "saturated.sumocfg"',
        f"step_length_s = {scenario.step_length_s!r}",
        f"end_s = {float(duration_s)!r}",
        "trajectory_every_s = 2.0",
        f'station_policy = "{policy}"',
        f'output_format = "{scenario.output_format}"',
        "[controller]",
    ]
    lines += [f"{k} = {_toml(v)}" for k, v in ctrl.items()]
    lines += ["[train]"] + [f"{k} = {v!r}" for k, v in scenario.train.as_dict().items()]
    for vtype, params in scenario.trains.items():
        lines += [f'[trains."{vtype}"]'] + [f"{k} = {v!r}" for k, v in params.as_dict().items()]
    cp = scenario.coupling
    if mode == "virtual_coupling" and cp.mode == "dynamic":
        lines += [
            "[coupling]",
            f'mode = "{cp.mode}"',
            f"min_common_m = {cp.min_common_m!r}",
            f"range_m = {cp.range_m!r}",
            f"check_every_s = {cp.check_every_s!r}",
            f'turnback = "{cp.turnback}"',
        ]
    elif mode == "virtual_coupling" and turnbacks:
        lines += ["[coupling]", f'turnback = "{cp.turnback}"']
    lines += [
        "[convoys]",
        "explicit = ["
        + ", ".join("[" + ", ".join(f'"{t}"' for t in c) + "]" for c in convoys)
        + "]",
    ]
    if delays_tau_s:
        links = [f for c in convoys for f in c[1:]]
        for j, f in enumerate(links):
            start = (j * 37.0) % DELAY_PERIOD_S
            while start < duration_s:
                lines += [
                    "[[t2t.delays]]",
                    f'follower = "{f}"',
                    f"start_s = {start!r}",
                    f"tau_s = {float(delays_tau_s)!r}",
                    f"end_s = {start + DELAY_EPISODE_S!r}",
                ]
                start += DELAY_PERIOD_S
    atomic.write_text(out_dir / "vc.toml", "\n".join(lines) + "\n")
    return out_dir


def origin_templates(scenario: Scenario, vehicles: dict, routes: ET.Element) -> list[list]:
    """The convoys a saturated demand copies: the scenario's first convoy on each distinct
    route, in the order of ``[convoys]``. A line has one; a network whose branches merge
    (y_line) has one per branch route, and the saturated convoys take turns among them."""
    out, seen = [], set()
    for convoy in scenario.convoys:
        key = tuple(_route_edges(routes, vehicles[convoy[0]]))
        if key not in seen:
            seen.add(key)
            out.append([vehicles[v] for v in convoy])
    if not out:
        raise ConfigError("convoys", "a saturated run copies a convoy: the scenario has none")
    return out


def common_stations(scenario: Scenario) -> list[str] | None:
    """Stations every origin's route of a saturated run calls at (the trunk of a network
    whose branches merge), in the first route's order; None for a line (one origin)."""
    files, vehicles, _ = _route_elements(scenario)
    templates = origin_templates(scenario, vehicles, _routes_root(files))
    if len(templates) < 2:
        return None
    calls = [
        [x.get("busStop") or x.get("trainStop") for x in t[0].findall("stop")] for t in templates
    ]
    return [sid for sid in calls[0] if sid and all(sid in c for c in calls[1:])]


def platform_length_m(lengths_m: list[float], d0_m: float, rule: str) -> float:
    """Platform length [m] of a platform rule: ``train``: the longest train + margin;
    ``convoy``: the convoy standing d0 apart (sum of lengths + (n - 1) d0) + margin."""
    if rule == "train":
        return max(lengths_m) + PLATFORM_MARGIN_M
    return sum(lengths_m) + (len(lengths_m) - 1) * d0_m + PLATFORM_MARGIN_M


def set_platform_lengths(
    out_dir: Path, files: dict, template: ET.Element, length_m: float, routes: ET.Element
) -> float:
    """Make every platform the template train stops at ``length_m`` long, ending where it
    ends now (the stop point); where its lane is too short, lengthen the station's track
    (:func:`vc_traci.sumo.platforms.lengthen_platforms`). Returns how much the first route
    edge grew at its start [m] (the vehicles' departPos are shifted by it)."""
    stations = [s.get("busStop") or s.get("trainStop") for s in template.findall("stop")]
    stations = [s for s in stations if s]
    adds = [out_dir / p.name for p in files["additional-files"]]
    short = {}
    for path in adds:
        tree = ET.parse(path)
        changed = False
        for stop in tree.getroot():
            if stop.tag not in ("trainStop", "busStop") or stop.get("id") not in stations:
                continue
            if stop.get("endPos") is None:
                raise ConfigError(
                    f"trainStop[{stop.get('id')!r}].endPos",
                    "a platform rule needs the platform's end (its stop point) given",
                    str(files["additional-files"][adds.index(path)]),
                )
            end = float(stop.get("endPos"))
            if end + 1e-9 < length_m:
                short[stop.get("id")] = length_m
                continue
            stop.set("startPos", f"{end - length_m:.3f}")
            changed = True
        if changed:
            atomic.write_text(path, ET.tostring(tree.getroot(), encoding="unicode"))
    if short:
        from ..sumo.platforms import lengthen_platforms

        net = out_dir / files["net-file"][0].name
        edges = _route_edges(routes, template)
        shifts = lengthen_platforms(net, adds, edges, short, out_dir)
        _shift_depart_positions(out_dir / "saturated.rou.xml", shifts["edge_shift_m"], edges)
        return shifts["edge_shift_m"].get(edges[0], 0.0) if edges else 0.0
    return 0.0


def extend_origin(
    out_dir: Path, files: dict, template: ET.Element, routes: ET.Element, extra_m: float
) -> float:
    """Lengthen the route's first edge at its start by ``extra_m`` [m] when the first
    station is on it, keeping that platform as it is; returns the shift of the edge's
    positions (0 when the first station is elsewhere)."""
    from ..sumo.platforms import lengthen_platforms

    edges = _route_edges(routes, template)
    first = next((s.get("busStop") or s.get("trainStop") for s in template.findall("stop")), None)
    adds = [out_dir / p.name for p in files["additional-files"]]
    for path in adds:
        tree = ET.parse(path)
        stop = next((e for e in tree.getroot() if e.get("id") == first), None)
        if stop is None:
            continue
        if not edges or not (stop.get("lane") or "").startswith(edges[0] + "_"):
            return 0.0
        start, end = float(stop.get("startPos", "0")), float(stop.get("endPos"))
        shifts = lengthen_platforms(
            out_dir / files["net-file"][0].name, adds, edges, {first: end + extra_m}, out_dir
        )
        shift = shifts["edge_shift_m"].get(edges[0], 0.0)
        tree = ET.parse(path)  # as rewritten: give the platform back its own length
        stop = next(e for e in tree.getroot() if e.get("id") == first)
        stop.set("startPos", f"{start + shift:.3f}")
        atomic.write_text(path, ET.tostring(tree.getroot(), encoding="unicode"))
        _shift_depart_positions(out_dir / "saturated.rou.xml", shifts["edge_shift_m"], edges)
        return shift
    return 0.0


def _lead_depart_pos(leader: ET.Element, files: dict) -> float:
    """The convoy leader's departPos [m from the first edge's start]: every saturated train
    starts there (or behind it). SUMO counts a negative departPos from the lane's end; a
    keyword (``base``, ``free``, ``last``, ...) gives no position to queue a convoy behind."""
    text = leader.get("departPos", "0")
    where = ",".join(str(p) for p in files["route-files"])
    try:
        pos = float(text)
    except ValueError:
        pos = float("nan")
    if not math.isfinite(pos):
        raise ConfigError(
            f"vehicle[{leader.get('id')!r}].departPos",
            f"a saturated run queues its trains behind the first convoy leader's departPos, "
            f"which must be a number of metres, got {text!r}",
            where,
        )
    if pos >= 0:
        return pos
    edges = _route_edges(_routes_root(files), leader)
    lane = f"{edges[0]}_0" if edges else ""
    length = _lane_lengths(files["net-file"][0]).get(lane)
    if length is None:
        raise ConfigError(
            f"vehicle[{leader.get('id')!r}].departPos",
            f"no lane {lane!r} in the net to count departPos {text} from",
            where,
        )
    return max(0.0, length + pos)


def _stop_edges(files: dict) -> dict[str, str]:
    """Stopping place id -> the edge of its lane, from the additional files."""
    out = {}
    for p in files["additional-files"]:
        for e in ET.parse(p).getroot():
            if e.tag in ("trainStop", "busStop") and e.get("lane"):
                out[e.get("id")] = e.get("lane").rpartition("_")[0]
    return out


def _routes_root(files: dict) -> ET.Element:
    root = ET.Element("routes")
    for p in files["route-files"]:
        root.extend(list(ET.parse(p).getroot()))
    return root


def _lane_lengths(net_file: Path) -> dict[str, float]:
    import gzip

    opener = gzip.open if str(net_file).endswith(".gz") else open
    with opener(net_file, "rb") as fh:
        root = ET.parse(fh).getroot()
    return {lane.get("id"): float(lane.get("length")) for lane in root.iter("lane")}


def _route_edges(routes: ET.Element, vehicle: ET.Element) -> list[str]:
    child = vehicle.find("route")
    if child is not None:
        return child.get("edges", "").split()
    for r in routes.iter("route"):
        if r.get("id") == vehicle.get("route"):
            return r.get("edges", "").split()
    return vehicle.get("edges", "").split()


def _shift_depart_positions(path: Path, edge_shift_m: dict[str, float], edges: list[str]) -> None:
    """Departure positions are offsets on the first edge: shift them with its lane start
    (only the vehicles that depart from that edge)."""
    shift = edge_shift_m.get(edges[0], 0.0) if edges else 0.0
    if not shift:
        return
    tree = ET.parse(path)
    for v in tree.getroot().iter("vehicle"):
        own = _route_edges(tree.getroot(), v)
        if own and own[0] != edges[0]:
            continue
        if v.get("departPos") not in (None, "", "base", "last", "free", "random", "max"):
            v.set("departPos", repr(float(v.get("departPos")) + shift))
    atomic.write_text(path, ET.tostring(tree.getroot(), encoding="unicode"))


def _controller_table(s: Scenario) -> dict:
    return s.controller.as_mapping()


def _toml(v) -> str:
    return f'"{v}"' if isinstance(v, str) else repr(v)


def run_mode(folder: str, out: str, mode: str, vc_signalling: str = "fixed_block") -> dict:
    """Run one saturated scenario (in a child process: one libsumo simulation per process)."""
    from ..sumo.runner import run_scenario

    scenario = load_scenario(folder)
    extra = sumo_signalling_args(mode, vc_signalling)
    result = run_scenario(
        scenario,
        out,
        vc=mode == "virtual_coupling",
        progress=False,
        extra_sumo_args=extra + ["--no-warnings", "true"],
    )
    return result.summary


def run_in_child(folder: str, out: str, mode: str, vc_signalling: str = "fixed_block") -> dict:
    """``run_mode`` in a fresh interpreter (:mod:`vc_traci.studies.isolation`)."""
    return run_json_child(
        "vc_traci.studies.capacity", [folder, out, mode, vc_signalling], f"{mode} run"
    )


if __name__ == "__main__":  # child entry point of run_in_child
    exit_with_parent()  # a killed compare leaves no run going on behind it
    print(json.dumps(run_mode(*sys.argv[1:5])))
