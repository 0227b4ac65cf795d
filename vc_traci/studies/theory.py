"""Theoretical minimum headways per station, from the rules SUMO's models follow.

``station_headways(folder, mode, signalling)`` reads a scenario folder (one route, trainStops as
platforms, rail signals at nodes, edge speed limits, per-vehicle ``<stop duration>`` dwells, a
Rail-model vType) and gives, for each station, the shortest cycle the station's rules allow,
with as many trains queued in front of it as can wait there (saturation). No libsumo/traci:
the running times are integrated here with SUMO's own update rules, step by step at the
scenario's step length, so that the discrete effects (a stop is reached on a step, a signal is
seen on a step) are those of the simulation. Headways are measured as the simulation measures
them: the time between two trains' fronts crossing ``PASS_BEYOND_M`` = 1 m past the platform
end (``vc_traci/sumo/recorder.py``), linearly interpolated within the step.

How each station's cycle is found: the trains run through a *local section* around the station
-- from two blocks (fixed block) or about 1.5 km (moving block) before the platform to where
the last train has left the platform's exit block -- with no other station stop, and enter it
at rest as soon as the section entry is free (the queue of saturation). The steady-state
interval between passes at the platform is the cycle. The same rules make the line's
bottleneck: in a saturated line every station passes trains at the bottleneck's rate once the
queue has spread. The first station is special: the trains are *inserted* there (departPos)
when SUMO's insertion check allows it, and the cycle is the dwell plus the time until the next
insertion is possible.

Rules used (SUMO 1.28; source file / function in eclipse-sumo/sumo):

Train motion, ``src/microsim/cfmodels/MSCFModel_Rail.cpp``:
- ``maxNextSpeed``: v' = min(vmax, v + dt (F(v) - R(v)) / (M massFactor)), with traction
  F = min(maxTraction, maxPower / v) [kN] and Davis resistance R = c0 + c1 v + c2 v^2 [kN],
  mass in t (kN / t = m/s^2).
- ``minNextSpeed``: the hardest braking is decel + R(v) / (M massFactor).
- ``stopSpeed`` (stops and red signals) = min(``maximumSafeStopSpeed(gap, decel, v, false, TS)``,
  maxNextSpeed); with the Euler update that is ``MSCFModel::maximumSafeStopSpeedEuler`` with
  headway TS: a discrete braking curve at ``decel`` that ends exactly at the stop point.
- ``freeSpeed`` (a lower speed limit ahead): the Rail model's own discrete braking curve at
  ``decel`` reaching the lower limit at the start of the slower lane.
- Speed limits hold for the whole train: a higher limit applies once the *rear* has left the
  slower section (``MSVehicle::planMoveInternal``, and seen in the runs: a train leaving the
  60 km/h curve accelerates when its rear passes km 6.678 + 100 m).

Signals, fixed block (``src/microsim/traffic_lights/MSRailSignal.cpp``, ``MSDriveWay.cpp``):
- a signal is green for the first approaching train iff its block (the track up to the next
  signal) holds no other train; a block is freed when the rear of the train in it has passed
  the next signal. Signals are updated at the start of a step from the positions at the end of
  the previous one (``MSRailSignalControl::updateSignals``), so a train sees a freed block in
  the step after it is freed.
- a train stops ``DIST_TO_STOPLINE_EXPECT_PRIORITY`` = 1 m before a red signal (the jmStoplineGap
  default in ``MSVehicle::planMoveInternal``; seen: trains wait at lane end - 1.001 m), braking on
  the ``stopSpeed`` curve; it reacts to a red signal only once it is within its braking distance
  (``canBrakeBeforeStopLine``), so a signal that turns green before then costs nothing.

Moving block (``--railsignal-moving-block``: signals no longer guard block occupancy),
``MSCFModel_Rail::followSpeed``:
- the follower keeps an *absolute* braking distance to the predecessor's rear: SUMO passes
  gap = (predecessor rear - follower front) - minGap, and at v >= 30 km/h the Rail model
  replaces the minGap by a hard-coded 50 m (gap = max(0, gap + minGap - 50)); then
  v' = min(maximumSafeStopSpeed(gap, decel, v, TS), maxNextSpeed): it can stop behind a
  leader that stopped dead.
- trains queue into an occupied platform (``MSStoppingPlace::getLastFreePos``): a train
  stopped at front position p occupies the platform back to its rear p - L; the next train's
  stop point is min(rear) - minGap; a position is accepted if ``MSStoppingPlace::fits``:
  pos >= endPos, or pos - startPos >= L / 2 (at least half the train on the platform). Each
  queued train dwells its full dwell where it stopped. So a platform takes
  n = 1 + floor((endPos - startPos - L/2 - (L + minGap)) / (L + minGap)) + ... trains; the
  function :func:`platform_capacity` counts them.

Station stops (``MSVehicle::processNextStop``): a train reaches its stop when its front is at
the stop point and it is halting; it stays ``duration`` and moves again in the following step
(seen: stop-output "started" 0.1 s after insertion, dwell 30 s, first movement 30.1 s later).

Also seen in SUMO 1.28 (and used here): a train *halted* on the platform behind another train
(held by the following rule, not by its stop curve) reaches its stop where it stands, provided
half of it is on the platform; so under moving block a convoy's leader dwells at 125 m behind
the previous convoy's follower at 235 m (convoys of 2), and at 235 m behind a ``sequential``
follower dwelling at 345 m. A train halted at 15 m (10 m on the platform) only waits there.

Virtual coupling (``virtual_coupling``): the convoy's leader is a SUMO train as above (signals
or moving block against the previous convoy's last train; a block counts as occupied by every
train of the previous convoy). The followers are stepped with vc_traci's own
:class:`~vc_traci.control.follower_step.FollowerStep` and the scenario's controller, as the
plugin steps them: the RBD d* = max(v_f^2 / (2 SB) - v_p^2 / (2 EB), 0) + d0 front to rear,
the track limit over the train, no stops under ``convoy`` (they queue d0 behind the leader and
leave with it: the within-convoy pass interval is (L + d0 + the RBD growth while
accelerating) / speed, integrated) and :class:`~vc_traci.control.stopping.StationStops` at the
platform's stop point under ``sequential``. trains/h = n 3600 / cycle.

Measured against SUMO (saturated ``metro_line_one_way``, 2400-3600 s, ``capacity.run_mode``): the
bottleneck station's cycle agrees to 0.0-0.4 % in every mode (fixed block S12 90.6 s, moving
block S01 40.5 s, VC convoy 2/3/4 x fixed/moving block, VC sequential 2/3/4 x fixed/moving
block), and the within-convoy pass interval to 0.01 s at the stations away from the origin.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

PASS_BEYOND_M = 1.0  # vc_traci/sumo/recorder.py: passes are counted 1 m beyond the platform end
STOPLINE_GAP_M = 1.0  # SUMO: DIST_TO_STOPLINE_EXPECT_PRIORITY (jmStoplineGap default)
NUMERICAL_EPS = 0.001  # SUMO's NUMERICAL_EPS (maximumSafeStopSpeedEuler)
POSITION_EPS = 0.1  # SUMO's POSITION_EPS
HALTING_MPS = 0.1  # SUMO_const_haltingSpeed
MB_SAFETY_GAP_M = 50.0  # MSCFModel_Rail::followSpeed: hard-coded margin at >= 30 km/h
MB_SAFETY_FROM_MPS = 30.0 / 3.6
MODES = ("fixed_block", "moving_block", "virtual_coupling")


# ---------------------------------------------------------------------------------------------
# Physics: SUMO's Rail model (MSCFModel_Rail) and the Euler stop curves of MSCFModel
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class RailPhysics:
    """A Rail-model vType: tractive effort, Davis resistance, braking, length, gaps (SI, kN)."""

    mass_t: float  # M [t]
    max_traction_kn: float
    max_power_kw: float
    res_c0_kn: float
    res_c1_kn: float  # kN / (m/s)
    res_c2_kn: float  # kN / (m/s)^2
    decel: float  # m/s^2
    length_m: float
    min_gap_m: float
    vmax: float
    mass_factor: float = 1.0

    @classmethod
    def from_vtype(cls, attrs: dict[str, str]) -> RailPhysics:
        def num(key, default=None):
            value = attrs.get(key)
            if value is None:
                if default is None:
                    raise ValueError(f"vType {attrs.get('id')!r} has no {key}")
                return default
            return float(value)

        return cls(
            mass_t=num("mass") / 1000.0,
            max_traction_kn=num("maxTraction"),
            max_power_kw=num("maxPower"),
            res_c0_kn=num("resCoef_constant"),
            res_c1_kn=num("resCoef_linear"),
            res_c2_kn=num("resCoef_quadratic"),
            decel=num("decel"),
            length_m=num("length"),
            min_gap_m=num("minGap", 2.5),
            vmax=num("maxSpeed"),
            mass_factor=num("massFactor", 1.05),
        )

    def resistance_kn(self, v: float) -> float:
        return self.res_c0_kn + self.res_c1_kn * v + self.res_c2_kn * v * v

    def traction_kn(self, v: float) -> float:
        return self.max_traction_kn if v <= 0 else min(self.max_power_kw / v, self.max_traction_kn)

    def accel(self, v: float) -> float:
        """Full-traction acceleration (F - R) / (M massFactor) [m/s^2]."""
        return (self.traction_kn(v) - self.resistance_kn(v)) / (self.mass_t * self.mass_factor)

    def max_next_speed(self, v: float, dt: float) -> float:
        if v >= self.vmax:
            return self.vmax
        return min(self.vmax, v + dt * self.accel(v))

    def min_next_speed(self, v: float, dt: float) -> float:
        a = self.decel + self.resistance_kn(v) / (self.mass_t * self.mass_factor)
        return max(v - dt * a, 0.0)

    def brake_gap(self, v: float, dt: float) -> float:
        """MSCFModel::brakeGap (Euler, headway 0) at ``decel``."""
        red = self.decel * dt
        steps = int(v / red)
        return dt * (steps * v - red * steps * (steps + 1) / 2.0)

    def stop_speed(self, gap: float, v: float, dt: float) -> float:
        """MSCFModel_Rail::stopSpeed: the Euler safe stop speed (headway TS), capped by
        traction."""
        return min(safe_stop_speed_euler(gap, self.decel, dt, dt), self.max_next_speed(v, dt))

    def free_speed(self, dist: float, target: float, dt: float) -> float:
        """MSCFModel_Rail::freeSpeed (Euler): brake to ``target`` over ``dist``."""
        v = target * dt
        if dist < v:
            return target
        b = self.decel * dt * dt
        y = max(0.0, ((math.sqrt((b + 2.0 * v) ** 2 + 8.0 * b * dist) - b) * 0.5 - v) / b)
        y_full = math.floor(y)
        exact = (y_full * y_full + y_full) * 0.5 * b + y_full * v + (v if y > y_full else 0.0)
        gain = y_full * self.decel * dt
        return max(0.0, dist - exact) / dt / (y_full + 1) + gain + target

    def follow_speed(self, gap_net: float, v: float, dt: float) -> float:
        """MSCFModel_Rail::followSpeed (moving block): ``gap_net`` = distance to the
        predecessor's rear minus minGap."""
        if v >= MB_SAFETY_FROM_MPS:
            gap_net = max(0.0, gap_net + self.min_gap_m - MB_SAFETY_GAP_M)
        return min(safe_stop_speed_euler(gap_net, self.decel, dt, dt), self.max_next_speed(v, dt))


def safe_stop_speed_euler(gap: float, decel: float, dt: float, headway: float) -> float:
    """MSCFModel::maximumSafeStopSpeedEuler: the speed from which braking by ``decel`` per step
    stops within ``gap`` (n steps of decel dt, plus a remainder spread over them)."""
    g = gap - NUMERICAL_EPS
    if g < 0:
        return 0.0
    b = decel * dt
    t, s = headway, dt
    n = math.floor(
        0.5 - ((t + (math.sqrt(s * s + 4.0 * (s * (2.0 * g / b - t) + t * t))) * -0.5) / s)
    )
    h = 0.5 * n * (n - 1) * b * s + n * b * t
    r = (g - h) / (n * s + t)
    return n * b + r


# ---------------------------------------------------------------------------------------------
# The line as the files describe it
# ---------------------------------------------------------------------------------------------
@dataclass
class Station:
    id: str
    start: float  # platform start, route coordinate [m]
    end: float  # platform end = stop point of the first train [m]
    dwell_s: float


@dataclass
class Line:
    """Route coordinates (distance along the route, internal junction lanes included)."""

    length: float
    signals: list[float]  # route coordinates of the rail signals (edge ends)
    signal_ids: list[str]
    limits: list[tuple[float, float, float]]  # (from, to, speed limit)
    stations: list[Station]
    depart_pos: float  # front of an inserted train
    step_s: float
    physics: RailPhysics
    station_policy: str = "convoy"
    convoy_size: int = 1
    followers: dict = field(default_factory=dict)  # VC follower parameters (SB, EB, ...)
    # A leg after a turnback (the route reversed on a pocket): no insertion; the trains come
    # out of the pocket, the front of the first one at ``reversed_front_m`` (route coordinate
    # of this leg, from the start of the pocket's reversed edge).
    reversed_front_m: float | None = None
    turnback_policy: str = "train"  # coupling.turnback of the scenario
    turnback: str = ""  # the pocket's edge (the leg before ends on it)
    # Where a train leaves this leg's station sections [m]: the end, or, on a leg that ends
    # in a pocket, where the train is wholly in it (the pocket's own cycle is the turnback's).
    leaves_at_m: float = math.inf
    approach_end_m: float = math.nan  # end of the edge before the pocket, previous leg [m]
    junction_exit_m: float = math.nan  # start of the edge after the reversed pocket edge [m]

    def limit_over(self, rear: float, front: float) -> float:
        """Lowest limit over [rear, front] (the whole train)."""
        out = math.inf
        for a, b, v in self.limits:
            if b > rear and a <= front:
                out = min(out, v)
        return out


def _sumocfg_files(scenario) -> tuple[Path, list[Path], list[Path]]:
    from ..config import read_sumocfg

    files = read_sumocfg(scenario.sumocfg, str(scenario.config_file))
    return (
        files["net-file"][0],
        list(files.get("route-files", [])),
        list(files.get("additional-files", [])),
    )


@dataclass
class _Net:
    lanes: dict  # lane id -> (length, speed)
    to_node: dict  # edge id -> node id
    node_type: dict  # junction id -> type
    via: dict  # (from edge, to edge) -> first internal lane
    via_of_lane: dict  # internal lane -> the next internal lane (if chained)
    bidi: dict = field(default_factory=dict)  # edge id -> its bidi twin


def _read_net(path: Path) -> _Net:
    """The parts of a SUMO .net.xml this module needs (plain XML, gzip accepted)."""
    import gzip

    opener = gzip.open if str(path).endswith(".gz") else open
    with opener(path, "rb") as fh:
        root = ET.parse(fh).getroot()
    lanes, to_node, via, via_of_lane = {}, {}, {}, {}
    for edge in root.iter("edge"):
        if edge.get("to"):
            to_node[edge.get("id")] = edge.get("to")
        for lane in edge.iter("lane"):
            lanes[lane.get("id")] = (float(lane.get("length")), float(lane.get("speed")))
    node_type = {j.get("id"): j.get("type") for j in root.iter("junction")}
    for c in root.iter("connection"):
        if c.get("from", "").startswith(":"):
            if c.get("via"):
                via_of_lane[f"{c.get('from')}_{c.get('fromLane')}"] = c.get("via")
        elif c.get("via"):
            via.setdefault((c.get("from"), c.get("to")), c.get("via"))
    bidi = {e.get("id"): e.get("bidi") for e in root.iter("edge") if e.get("bidi")}
    return _Net(lanes, to_node, node_type, via, via_of_lane, bidi)


def read_line(folder: str | Path) -> Line:
    """Read route, platforms, signals, limits, dwell and the vType from a scenario folder
    (the route's first leg: up to its first turnback, :func:`read_legs`)."""
    return read_legs(folder)[0]


def read_legs(folder: str | Path) -> list[Line]:
    """The legs of the first vehicle's route, split where it turns back (an edge followed by
    its bidi twin): one :class:`Line` each, in its own route coordinates. A leg after a
    turnback starts on the pocket's reversed edge, with the trains that come out of it
    (``reversed_front_m``); its stations are those after the reversal."""
    from ..config import load_scenario

    folder = Path(folder)
    scenario = load_scenario(folder)
    net_file, route_files, add_files = _sumocfg_files(scenario)
    net = _read_net(net_file)
    vtypes: dict[str, dict] = {}
    routes: dict[str, list[str]] = {}
    vehicles = []
    for p in route_files:
        root = ET.parse(p).getroot()
        for vt in root.iter("vType"):
            vtypes[vt.get("id")] = dict(vt.attrib)
        for r in root.iter("route"):
            if r.get("id"):
                routes[r.get("id")] = r.get("edges").split()
        vehicles += list(root.iter("vehicle"))
    if not vehicles:
        raise ValueError(f"{folder}: no vehicles")
    first = vehicles[0]
    route_ref = first.get("route")
    if route_ref in routes:
        edges = routes[route_ref]
    else:
        inner = first.find("route")
        edges = inner.get("edges").split()
    physics = RailPhysics.from_vtype(vtypes[first.get("type")])
    cuts = [i + 1 for i in range(len(edges) - 1) if net.bidi.get(edges[i]) == edges[i + 1]]
    bounds = list(zip([0] + cuts, cuts + [len(edges)], strict=True))
    platforms = {}
    for p in add_files:
        root = ET.parse(p).getroot()
        for tag in ("trainStop", "busStop"):
            for st in root.iter(tag):
                platforms[st.get("id")] = st
    calls = [
        (stop.get("busStop") or stop.get("trainStop"), float(stop.get("duration", 0.0)))
        for stop in first.iter("stop")
    ]
    size = max((len(c) for c in scenario.convoys), default=1)
    tp = scenario.train_for(first.get("type"))
    legs, call, prev_leg = [], 0, {}
    for j, (lo, hi) in enumerate(bounds):
        leg = _leg(net, edges[lo:hi], platforms)
        stations = []
        # the calls in route order on this leg (SUMO: each at or beyond the previous one)
        while call < len(calls) and calls[call][0] in leg["stops"]:
            sid, dwell = calls[call]
            a, b = leg["stops"][sid]
            if not stations or b >= stations[-1].end:
                stations.append(Station(sid, a, b, dwell))
            call += 1
        approach_end = math.nan
        if j == 0:
            dep = first.get("departPos", "0")
            depart_pos = leg["starts"][edges[0]] + float(dep)
            reversed_front = None
        else:
            depart_pos = math.nan
            before = edges[lo - 2] if lo >= 2 else edges[lo - 1]
            approach_end = prev_leg["starts"][before] + net.lanes[f"{before}_0"][0]
            if before == edges[lo - 1]:  # the route starts on the pocket
                approach_end = 0.0
            terminal = terminal_platform(legs[-1], approach_end)
            reversed_front = (
                _reversed_front_m(legs[-1], approach_end)
                if terminal is None
                else legs[-1].length - terminal.end + physics.length_m
            )
        legs.append(
            Line(
                length=leg["length"],
                signals=leg["signals"],
                signal_ids=leg["signal_ids"],
                limits=leg["limits"],
                stations=stations,
                depart_pos=depart_pos,
                step_s=scenario.step_length_s,
                physics=physics,
                station_policy=scenario.station_policy,
                convoy_size=size,
                followers={"params": tp, "controller": scenario.controller},
                reversed_front_m=reversed_front,
                turnback_policy=scenario.coupling.turnback,
                turnback=edges[lo - 1] if j else "",
                approach_end_m=approach_end,
                junction_exit_m=(
                    leg["starts"][edges[lo + 1]] if j and lo + 1 < hi else leg["length"]
                ),
            )
        )
        prev_leg = leg
    for before, after in zip(legs[:-1], legs[1:], strict=True):
        before.leaves_at_m = after.approach_end_m + physics.length_m
    for leg in legs:
        leg.leaves_at_m = min(leg.leaves_at_m, leg.length)
    return legs


def terminal_platform(approach: Line, approach_end_m: float) -> Station | None:
    """The platform of ``approach`` on the track its route reverses on (a platform
    turnback: the train dwells there, then reverses where it stopped), if any."""
    on = [st for st in approach.stations if st.start >= approach_end_m - POSITION_EPS]
    return on[-1] if on else None


def _reversed_front_m(approach: Line, approach_end_m: float) -> float:
    """Front [m from the reversed edge's start] of the first train out of a pocket.

    A train SUMO drives brakes as hard as it can (``minNextSpeed``) once its rear has left
    the approach edge (seen in SUMO 1.28: it halts 137.9 m into a 447 m pocket entered at
    11.11 m/s by a 100 m train) and reverses when halted; its new front is its old rear."""
    ph, dt = approach.physics, approach.step_s
    x = ph.length_m + approach_end_m  # the rear leaves the approach edge
    v = approach.limit_over(x - ph.length_m, x)
    while v > HALTING_MPS:
        v = ph.min_next_speed(v, dt)
        x += v * dt
    return approach.length - x + ph.length_m


def _convoy_front_m(physics: RailPhysics, size: int, d0_m: float) -> float:
    """Front [m from the reversed edge's start] of the first train out of a pocket under
    ``coupling.turnback = "convoy"`` (:mod:`vc_traci.sumo.turnback`): the leader stood
    ``POCKET_END_M`` short of the end, each follower d0 + ``BLOCK_MARGIN_M`` behind the train
    ahead, and the last train in comes out first."""
    from ..config import POCKET_END_M
    from ..sumo.turnback import BLOCK_MARGIN_M

    gap = d0_m + BLOCK_MARGIN_M
    return POCKET_END_M + physics.length_m + (size - 1) * (physics.length_m + gap)


def _leg(net: _Net, edges: list[str], platforms: dict) -> dict:
    """Route coordinates of one leg: edge starts, limits, signals, platforms on it."""
    starts: dict[str, float] = {}
    limits: list[tuple[float, float, float]] = []
    signals: list[float] = []
    signal_ids: list[str] = []
    s = 0.0
    for i, eid in enumerate(edges):
        lane = net.lanes[f"{eid}_0"]
        starts[eid] = s
        limits.append((s, s + lane[0], lane[1]))
        s += lane[0]
        node = net.to_node[eid]
        if net.node_type.get(node) == "rail_signal":
            signals.append(s)
            signal_ids.append(node)
        if i + 1 < len(edges):
            via = net.via.get((eid, edges[i + 1]), "")
            for _ in range(16):  # internal lanes chain at most a few times
                if not via:
                    break
                length, speed = net.lanes[via]
                limits.append((s, s + length, speed))
                s += length
                via = net.via_of_lane.get(via, "")
    merged: list[tuple[float, float, float]] = []
    for a, b, lim in limits:  # one segment per run of equal limits
        if merged and merged[-1][2] == lim:
            merged[-1] = (merged[-1][0], b, lim)
        else:
            merged.append((a, b, lim))
    stops = {}
    for sid, st in platforms.items():
        lane = st.get("lane") or ""
        eid = lane.rsplit("_", 1)[0]
        if eid in starts:
            stops[sid] = (
                starts[eid] + _lane_pos(st.get("startPos"), 0.0, net.lanes[lane][0]),
                starts[eid] + _lane_pos(st.get("endPos"), None, net.lanes[lane][0]),
            )
    return {
        "starts": starts,
        "limits": merged,
        "signals": signals,
        "signal_ids": signal_ids,
        "length": s,
        "stops": stops,
    }


def _lane_pos(text: str | None, default: float | None, lane_length: float) -> float:
    """A stopping place's position on its lane as SUMO reads it: missing is ``default`` (the
    lane's end for endPos), a negative one counts from the lane's end."""
    if text is None:
        return lane_length if default is None else default
    pos = float(text)
    return lane_length + pos if pos < 0 else pos


def platform_capacity(start: float, end: float, length: float, min_gap: float) -> int:
    """Trains that queue into a platform and dwell there together under moving block
    (``MSStoppingPlace::fits``: at least half the train on the platform)."""
    n, pos = 1, end - length  # the first train stops at the end; pos = its rear
    while True:
        stop = pos - min_gap - NUMERICAL_EPS
        if stop - start >= length / 2.0:
            n += 1
            pos = stop - length
        else:
            return n


# ---------------------------------------------------------------------------------------------
# A few trains through one station, by SUMO's rules
# ---------------------------------------------------------------------------------------------
@dataclass
class _Train:
    x: float
    v: float = 0.0
    stop_at: float | None = None  # stop point of the current stop
    dwell_left: float | None = None  # >0 while dwelling
    done_stop: bool = False
    passed: float | None = None  # pass time at the line
    waited_at: set = field(default_factory=set)
    fits: bool = True  # moving block: the current stop point is a place to dwell at


def _simulate_station(
    line: Line,
    st: Station,
    moving: bool,
    n_trains: int = 7,
    t_max: float = 3000.0,
) -> tuple[list[float], list[_Train]]:
    """Pass times at ``st`` of ``n_trains`` queued trains; returns (times, trains)."""
    ph = line.physics
    dt = line.step_s
    length, dwell = ph.length_m, st.dwell_s
    line_x = st.end + PASS_BEYOND_M
    sig = np.array(line.signals)
    home, origin, entry, first_sig = _section(line, st, moving)

    def room(last: _Train) -> bool:
        rear = last.x - length
        if origin and not moving:
            return rear > first_sig  # the insertion block must be free
        return rear - ph.min_gap_m > entry + (0.0 if origin else 1.0)

    trains: list[_Train] = []
    pending = n_trains
    t = 0.0
    stopped_rears: dict[int, float] = {}

    while t < t_max:
        # insertion at the section entry, at rest, as soon as there is room
        if pending and (not trains or room(trains[-1])):
            trains.append(_Train(x=entry, stop_at=entry if origin else None))
            pending -= 1
        new_v = []
        for i, tr in enumerate(trains):
            v = tr.v
            if tr.dwell_left is not None:
                new_v.append(0.0)
                continue
            vn = ph.max_next_speed(v, dt)
            vn = min(vn, line.limit_over(tr.x - length, tr.x))
            # lower limits ahead
            for a, _b, lim in line.limits:
                if a > tr.x and lim < vn:
                    d = a - tr.x
                    if d > 2000:
                        break
                    vn = min(vn, ph.free_speed(d, lim, dt))
            # the station stop
            if not tr.done_stop:
                if moving:
                    # MSStoppingPlace::getLastFreePos / fits: queue behind the stopped
                    # trains; a place that does not fit is only a place to wait at
                    rears = [r for j, r in stopped_rears.items() if j != i]
                    target, tr.fits = st.end, True
                    if rears:
                        cand = min(rears) - ph.min_gap_m - NUMERICAL_EPS
                        if cand < st.end:
                            target = cand
                            tr.fits = cand - st.start >= length / 2.0
                    tr.stop_at = target
                else:
                    tr.stop_at = st.end
                vn = min(vn, ph.stop_speed(tr.stop_at - tr.x, v, dt))
            if i > 0:
                pred = trains[i - 1]
                rear = pred.x - length
                if moving:
                    vn = min(vn, ph.follow_speed(rear - tr.x - ph.min_gap_m, v, dt))
                else:
                    # next signal ahead and whether its block is occupied by the predecessor
                    k = int(np.searchsorted(sig, tr.x + 1e-9, side="left"))
                    while k < len(sig):
                        s_pos = sig[k]
                        seen = s_pos - tr.x
                        if seen > ph.brake_gap(v, dt) + 1000.0:
                            break
                        nb = k + 1  # block after the signal: (sig[k], sig[k+1]]
                        upper = sig[nb] if nb < len(sig) else line.leaves_at_m
                        occupied = any(
                            s_pos < o.x <= line.leaves_at_m and o.x - length < upper
                            for o in trains[:i]
                        )
                        if occupied:
                            if seen - 0.0 >= ph.brake_gap(v, dt):
                                vn = min(vn, ph.stop_speed(seen - STOPLINE_GAP_M, v, dt))
                                if v < HALTING_MPS and seen < STOPLINE_GAP_M + 1.0:
                                    tr.waited_at.add(k)
                            break
                        k += 1
            vn = max(vn, ph.min_next_speed(v, dt))
            new_v.append(vn)
        for tr, vn in zip(trains, new_v, strict=True):
            if tr.dwell_left is not None:
                tr.dwell_left -= dt
                if tr.dwell_left <= 1e-9:
                    tr.dwell_left = None
                    tr.done_stop = True
                continue
            x0 = tr.x
            tr.v = vn
            tr.x += vn * dt
            if tr.passed is None and x0 <= line_x < tr.x:
                frac = (line_x - x0) / (tr.x - x0)
                tr.passed = t + dt * frac
        t += dt
        # stops reached (after the move: the dwell counts from this step)
        for i, tr in enumerate(trains):
            if (
                not tr.done_stop
                and tr.dwell_left is None
                and tr.stop_at is not None
                and tr.v <= HALTING_MPS
                and tr.stop_at - tr.x < POSITION_EPS
                and tr.x >= st.start
                and tr.fits
            ):
                # SUMO: the first movement comes ``duration`` after the arrival step
                tr.dwell_left = dwell - dt
                stopped_rears[i] = tr.x - length
        for i in list(stopped_rears):
            if trains[i].done_stop:
                del stopped_rears[i]
        if not pending and trains[-1].passed is not None:
            break
    return [tr.passed for tr in trains], trains


def _section(line: Line, st: Station, moving: bool) -> tuple[int, bool, float, float]:
    """The local section of a station's cycle: ``(home, origin, entry, first_sig)``.

    ``home`` indexes the last signal before the platform, ``origin`` says the trains are
    inserted at this station. The entry is two signals before the home signal (fixed block) or
    1.5 km before the platform (moving block); at the origin, the insertion point (departPos).
    ``first_sig`` is the first signal at or after the entry [m]."""
    sig = np.array(line.signals)
    home = int(np.searchsorted(sig, st.start, side="right")) - 1  # last signal before start
    origin = _origin(line, st)
    if origin:
        entry = line.depart_pos
    elif moving:
        entry = max(st.start - 1500.0, 0.0)
    else:
        entry = sig[max(home - 2, 0)] - STOPLINE_GAP_M if home >= 0 else 0.0
    if line.reversed_front_m is not None:
        # After a turnback the trains come out of the pocket: no train stands further back
        # than the reversed front.
        entry = max(entry, line.reversed_front_m)
    first_sig = sig[int(np.searchsorted(sig, entry, side="left"))] if len(sig) else math.inf
    return home, origin, entry, first_sig


def _steady_interval(times: list[float], group: int = 1) -> float:
    """Mean pass interval over the last ``2 group`` intervals (whole platform groups)."""
    t = sorted(x for x in times if x is not None)
    k = min(2 * group, len(t) - 1)
    if k < 1:
        return math.nan
    return (t[-1] - t[-1 - k]) / k


def _signal_name(line: Line, k: int) -> str:
    return line.signal_ids[k] if 0 <= k < len(line.signal_ids) else f"signal {k}"


def independent_cycle(line: Line, st: Station, moving: bool) -> tuple[float, str]:
    """Steady pass interval [s] of independent trains at ``st`` and what binds it."""
    ph = line.physics
    group = platform_capacity(st.start, st.end, ph.length_m, ph.min_gap_m) if moving else 1
    n = 3 * group + 3
    times, trains = _simulate_station(line, st, moving, n_trains=n)
    cycle = _steady_interval(times, group)
    origin = _origin(line, st)
    waited = sorted(trains[-2].waited_at)
    sig = np.array(line.signals)
    if origin:
        what = (
            "insertion at departPos after the block is free"
            if not moving
            else ("insertion at departPos minGap behind the previous train")
        )
    elif moving:
        what = f"{group} train(s) queue into the platform, following at absolute braking distance"
    else:
        names = []
        for k in waited:
            where = "home" if sig[k] <= st.start else "exit" if sig[k] >= st.end else "platform"
            names.append(f"{where} signal {_signal_name(line, k)}")
        what = (" + ".join(names) or "no signal stop") + " + clearing the platform block"
    return cycle, f"{what} + dwell {st.dwell_s:g} s"


# ---------------------------------------------------------------------------------------------
# Virtual coupling: convoys whose followers run vc_traci's own controller
# ---------------------------------------------------------------------------------------------
def _simulate_vc(
    line: Line,
    st: Station,
    size: int,
    policy: str,
    moving: bool,
    n_convoys: int = 6,
    t_max: float = 3000.0,
) -> list[list[float]]:
    """Pass times at ``st`` of every train of ``n_convoys`` queued convoys of ``size`` trains.

    Leaders: SUMO's Rail model with the line's signalling (fixed block: a block is occupied by
    any train of another convoy; moving block: :meth:`RailPhysics.follow_speed` behind the
    previous convoy's last train). Followers: :class:`FollowerStep` with the scenario's
    controller, exactly as the plugin steps them (track limit over the train, no stops under
    the ``convoy`` policy; the ``sequential`` policy's :class:`StationStops` at the platform's
    stop point). The convoys enter the section at rest, the followers ``d0`` apart.
    """
    from ..control import stopping, train
    from ..control.channel import T2TChannel
    from ..control.controller import FollowerController
    from ..control.follower_step import FollowerStep

    ph, dt = line.physics, line.step_s
    tp, cparams = line.followers["params"], line.followers["controller"]
    length, d0 = ph.length_m, cparams.d0_m
    line_x = st.end + PASS_BEYOND_M
    sig = np.array(line.signals)
    home, origin, entry, first_sig = _section(line, st, moving)
    gap0 = d0
    if line.reversed_front_m is not None and line.turnback_policy == "convoy" and size > 1:
        # A convoy that turned back as one leaves from where it reversed, standing as it
        # stood to reverse (it waits in the pocket until the way ahead is clear).
        from ..sumo.turnback import BLOCK_MARGIN_M

        gap0 = d0 + BLOCK_MARGIN_M
        entry = _convoy_front_m(ph, size, d0)
        first_sig = sig[int(np.searchsorted(sig, entry, side="left"))] if len(sig) else math.inf
    m = size - 1
    nf = n_convoys * m
    fparams = train.TrainArrays.stack([tp] * nf)
    controller = FollowerController(cparams, fparams, [length] * nf, [tp.emergency_brake] * nf)
    fstep = FollowerStep(controller, T2TChannel(nf, dt))
    stops = None
    if policy == "sequential" and nf:
        stops = stopping.StationStops(
            np.full((nf, 1), st.end), np.full((nf, 1), st.dwell_s), np.full(nf, tp.service_brake)
        )
    # state of all trains: index c * size + k
    n = n_convoys * size
    x = np.array(
        [entry - k * (length + d0) - 1e4 * (c + 1) for c in range(n_convoys) for k in range(size)]
    )
    v = np.zeros(n)
    a = np.zeros(n)
    inserted = np.zeros(n_convoys, bool)
    leaders = [_Train(x=x[c * size]) for c in range(n_convoys)]
    passed = np.full(n, np.nan)
    fol = np.array([c * size + k for c in range(n_convoys) for k in range(1, size)], int)
    pred = fol - 1
    t = 0.0
    while t < t_max:
        c_new = int(np.argmin(inserted)) if not inserted.all() else -1
        if c_new >= 0:
            ok = c_new == 0
            if not ok:
                last = c_new * size - 1
                rear = x[last] - length
                ok = (
                    rear > first_sig
                    if (origin and not moving)
                    else (rear - ph.min_gap_m > entry + (0.0 if origin else 1.0))
                )
            if ok:
                inserted[c_new] = True
                for k in range(size):
                    x[c_new * size + k] = entry - k * (length + gap0)
                    v[c_new * size + k] = 0.0
                leaders[c_new] = _Train(x=entry, stop_at=entry if origin else st.end)
        vn = v.copy()
        # leaders
        for c in range(n_convoys):
            if not inserted[c]:
                continue
            tr = leaders[c]
            i = c * size
            tr.x, tr.v = x[i], v[i]
            if tr.dwell_left is not None:
                vn[i] = 0.0
                continue
            w = ph.max_next_speed(tr.v, dt)
            w = min(w, line.limit_over(tr.x - length, tr.x))
            for lo, _, lim in line.limits:
                if lo > tr.x and lim < w:
                    if lo - tr.x > 2000:
                        break
                    w = min(w, ph.free_speed(lo - tr.x, lim, dt))
            if not tr.done_stop:
                tr.stop_at = st.end
                w = min(w, ph.stop_speed(st.end - tr.x, tr.v, dt))
            if c > 0 and inserted[c - 1]:
                lo_i, hi_i = (c - 1) * size, c * size  # the previous convoy
                if moving:
                    rear = x[hi_i - 1] - length
                    w = min(w, ph.follow_speed(rear - tr.x - ph.min_gap_m, tr.v, dt))
                else:
                    fronts, rears = x[lo_i:hi_i], x[lo_i:hi_i] - length
                    k = int(np.searchsorted(sig, tr.x + 1e-9, side="left"))
                    while k < len(sig):
                        seen = sig[k] - tr.x
                        if seen > ph.brake_gap(tr.v, dt) + 1000.0:
                            break
                        upper = sig[k + 1] if k + 1 < len(sig) else line.leaves_at_m
                        inside = (fronts > sig[k]) & (fronts <= line.leaves_at_m)
                        if np.any(inside & (rears < upper)):
                            if seen >= ph.brake_gap(tr.v, dt):
                                w = min(w, ph.stop_speed(seen - STOPLINE_GAP_M, tr.v, dt))
                            break
                        k += 1
            vn[i] = max(w, ph.min_next_speed(tr.v, dt))
        # followers (all at once, as the plugin does)
        if nf:
            limit = np.array([min(line.limit_over(x[j] - length, x[j]), ph.vmax) for j in fol])
            cap = None if stops is None else stops.update(t, x[fol], v[fol])
            res = fstep.step(
                t,
                x[fol],
                v[fol],
                x[pred],
                v[pred],
                a[pred],
                speed_limit_mps=limit,
                accel_cap_mps2=cap,
            )
            live = inserted[fol // size]
            vn[fol] = np.where(live, res.speed_next_mps, 0.0)
        live_all = np.repeat(inserted, size)
        x0 = x.copy()
        for c in range(n_convoys):
            tr = leaders[c]
            if inserted[c] and tr.dwell_left is not None:
                tr.dwell_left -= dt
                if tr.dwell_left <= 1e-9:
                    tr.dwell_left = None
                    tr.done_stop = True
        a = np.where(live_all, (vn - v) / dt, 0.0)
        v = np.where(live_all, vn, v)
        x = np.where(live_all, x + v * dt, x)
        cross = live_all & np.isnan(passed) & (x0 <= line_x) & (x > line_x)
        if cross.any():
            frac = (line_x - x0[cross]) / (x[cross] - x0[cross])
            passed[cross] = t + dt * frac
        t += dt
        for c in range(n_convoys):
            tr = leaders[c]
            i = c * size
            tr.x, tr.v = x[i], v[i]
            # a stop is reached at the stop point, or (moving block) wherever the leader
            # halts on the platform behind another train, if half of it is on the platform
            # (seen in SUMO 1.28: a convoy's leader dwells at 125 m behind the previous
            # convoy's follower standing at 235 m, or at 235 m behind a sequential follower
            # dwelling at 345 m; a train halted at 15 m does not dwell)
            halted_in_platform = moving and st.start + length / 2.0 <= tr.x <= st.end
            if (
                inserted[c]
                and not tr.done_stop
                and tr.dwell_left is None
                and tr.v <= HALTING_MPS
                and (tr.stop_at - tr.x < POSITION_EPS or halted_in_platform)
            ):
                tr.dwell_left = st.dwell_s - dt
        if inserted.all() and not np.isnan(passed[-1]):
            break
    return [list(passed[c * size : (c + 1) * size]) for c in range(n_convoys)]


# ---------------------------------------------------------------------------------------------
# Turnbacks: a route that reverses on a pocket
# ---------------------------------------------------------------------------------------------
def _leader_speed(line: Line, x: float, v: float, stop_at: float | None = None) -> float:
    """SUMO's Rail model on ``line`` without other trains: traction, the limit over the
    train, lower limits ahead, and a stop at ``stop_at``."""
    ph, dt = line.physics, line.step_s
    w = min(ph.max_next_speed(v, dt), line.limit_over(x - ph.length_m, x))
    for lo, _, lim in line.limits:
        if lo > x and lim < w:
            if lo - x > 2000:
                break
            w = min(w, ph.free_speed(lo - x, lim, dt))
    if stop_at is not None:
        w = min(w, ph.stop_speed(stop_at - x, v, dt))
    return max(w, ph.min_next_speed(v, dt))


def independent_turnback_cycle(into: Line, out: Line) -> tuple[float, str]:
    """Shortest interval [s] between trains turning back on their own (SUMO drives them).

    A train stands at the pocket's entry signal (1 m before it) until the one before it has
    left the pocket. It runs in, brakes as hard as it can once its rear has left the approach
    edge, halts and reverses in the next step (SUMO 1.28, :func:`_reversed_front_m`), then
    runs out; the pocket is free when its rear has passed the junction (the start of the
    edge after the pocket), and the next train sees that one step later (signals are set at
    the start of a step). The way beyond the junction is taken as clear: a station or block
    beyond it that holds trains longer is its own row of the table."""
    ph, dt = into.physics, into.step_s
    terminal = terminal_platform(into, out.approach_end_m)
    x, v, t = out.approach_end_m - STOPLINE_GAP_M, 0.0, 0.0
    while v > HALTING_MPS or t == 0.0:
        if terminal is not None:  # to its stop at the terminal platform
            v = _leader_speed(into, x, v, terminal.end)
        elif x - ph.length_m >= out.approach_end_m:
            v = ph.min_next_speed(v, dt)
        else:
            v = _leader_speed(into, x, v)
        x += v * dt
        t += dt
        if t > 3600.0:
            return math.nan, "never halts in the pocket"
    if terminal is not None:
        t += terminal.dwell_s  # its dwell at the terminal platform
    t += dt  # the reversal
    halt = x
    x, v = into.length - x + ph.length_m, 0.0
    while x - ph.length_m < out.junction_exit_m:
        v = _leader_speed(out, x, v)
        x += v * dt
        t += dt
    stand = (
        f"halts {halt - out.approach_end_m:.1f} m in"
        if terminal is None
        else f"dwells {terminal.dwell_s:g} s at {terminal.id}"
    )
    return t + dt, (
        f"run into {out.turnback} ({stand}), reverse, run out until the rear clears the junction"
    )


def convoy_turnback_cycle(into: Line, out: Line, size: int) -> tuple[float, str]:
    """Shortest interval [s] between convoys of ``size`` turning back as one
    (``coupling.turnback = "convoy"``, :mod:`vc_traci.sumo.turnback`).

    The convoy stands at the pocket's entry signal, its followers d0 apart, until the previous
    convoy has left the pocket. The leader (SUMO) runs in to a stop ``POCKET_END_M`` short of
    the pocket's end; the followers (:class:`FollowerStep`, the scenario's controller) close
    up behind it. When the last train halts the trains reverse last in, first out, one a step
    (as measured); the last train in leads out (SUMO), the others follow it under the
    controller, and the pocket is free when the old leader's rear has passed the junction."""
    from ..config import POCKET_END_M
    from ..control import train
    from ..control.channel import T2TChannel
    from ..control.controller import FollowerController
    from ..control.follower_step import FollowerStep

    ph, dt = into.physics, into.step_s
    tp, cparams = into.followers["params"], into.followers["controller"]
    length, d0 = ph.length_m, cparams.d0_m
    nf = size - 1

    def stepper():
        fparams = train.TrainArrays.stack([tp] * nf)
        ctl = FollowerController(cparams, fparams, [length] * nf, [tp.emergency_brake] * nf)
        return FollowerStep(ctl, T2TChannel(nf, dt))

    def run(line, x, stop_at, done, t, v=None, a=None):
        v = np.zeros(size) if v is None else v
        a = np.zeros(size) if a is None else a
        fstep = stepper()
        while not done(x, v, t):
            vn = v.copy()
            vn[0] = _leader_speed(line, x[0], v[0], stop_at)
            limit = np.array([line.limit_over(x[k] - length, x[k]) for k in range(1, size)])
            res = fstep.step(t, x[1:], v[1:], x[:-1], v[:-1], a[:-1], speed_limit_mps=limit)
            vn[1:] = res.speed_next_mps
            a, v = (vn - v) / dt, vn
            x = x + v * dt
            t += dt
            if t > 7200.0:
                return x, math.nan, v, a
        return x, t, v, a

    pocket_end = into.length - POCKET_END_M
    x = np.array([out.approach_end_m - STOPLINE_GAP_M - k * (length + d0) for k in range(size)])
    v = a = None
    terminal = terminal_platform(into, out.approach_end_m)
    if terminal is not None:  # the leader's dwell at the terminal platform first
        x, t, v, a = run(into, x, terminal.end, lambda x, v, t: v[0] < HALTING_MPS and t > 0.0, 0.0)
        if t == t:
            until = t + terminal.dwell_s
            x, t, v, a = run(into, x, terminal.end, lambda x, v, t: t >= until - 1e-9, t, v, a)
        if t != t:
            return math.nan, f"the convoy never dwells at {terminal.id}"
    else:
        t = 0.0

    def standing(x, v, t):
        return abs(pocket_end - x[0]) < POSITION_EPS and (v < HALTING_MPS).all()

    x, t, v, a = run(into, x, pocket_end, standing, t, v, a)
    if t != t:
        return math.nan, "the convoy never stands in the pocket"
    t += size * dt  # the reversals, last in first, one a step
    x = (into.length - x + length)[::-1]  # the last train in leads
    x, t, _, _ = run(out, x, None, lambda x, v, t: x[-1] - length >= out.junction_exit_m, t)
    stand = "stand" if terminal is None else f"dwell {terminal.dwell_s:g} s at {terminal.id}"
    return t + dt, (
        f"{size} trains run into {out.turnback} as one, {stand}, reverse last in first out "
        "and run out until the last rear clears the junction"
    )


def _origin(line: Line, st: Station) -> bool:
    return st.start <= line.depart_pos <= st.end + POSITION_EPS


def station_headways(folder: str | Path, mode: str, signalling: str = "fixed_block", stations=None):
    """Theoretical minimum headway per station (route order) of a scenario folder.

    Columns: ``station, position_m`` (platform end along the route), ``cycle_s`` (the
    shortest time per convoy cycle; for independent trains the headway), ``trains_per_cycle``,
    ``trains_per_h``, ``convoys_per_h``, ``within_convoy_s`` (VC: the mean front-to-front pass
    interval of consecutive trains of one convoy) and ``binding`` (what limits the cycle).

    ``fixed_block`` / ``moving_block``: every vehicle an independent train. ``virtual_coupling``:
    convoys of the size of the folder's ``[convoys]``, with its ``station_policy``, separated by
    ``signalling`` (the leader obeys it; the convoy clears blocks as one long train).
    ``stations`` (ids) restricts the table to those stations.
    """
    import pandas as pd

    if mode not in MODES:
        raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
    if signalling not in ("fixed_block", "moving_block"):
        raise ValueError(f"signalling must be fixed_block or moving_block, got {signalling!r}")
    rows = []
    legs = read_legs(folder)
    for j, line in enumerate(legs):
        if j:
            row = _turnback_row(legs[j - 1], line, mode)
            rows.append(row)
            # A terminal platform on the reversing track is taken until its train has
            # reversed and left: its cycle is the turnback's.
            terminal = terminal_platform(legs[j - 1], line.approach_end_m)
            for k, r in enumerate(rows):
                if terminal is not None and r["station"] == terminal.id and r["kind"] == "station":
                    rows[k] = _row(
                        terminal.id, "station", r["position_m"], row["cycle_s"],
                        row["trains_per_cycle"], math.nan,
                        f"platform turnback: the cycle of {line.turnback}",
                    )  # fmt: skip
        rows += _station_rows(line, mode, signalling, stations)
    return pd.DataFrame(rows)


def _turnback_row(into: Line, out: Line, mode: str) -> dict:
    """The table row of a turnback: its own cycle with the way beyond it clear."""
    n = out.convoy_size if mode == "virtual_coupling" else 1
    if n > 1 and out.turnback_policy == "convoy":
        cycle, binding = convoy_turnback_cycle(into, out, n)
    elif n > 1:
        cycle, binding = math.nan, 'coupling.turnback = "train": not modelled'
    else:
        cycle, binding = independent_turnback_cycle(into, out)
    return _row(out.turnback, "turnback", into.length, cycle, n, math.nan, binding)


def _row(place, kind, position_m, cycle_s, n, within_s, binding) -> dict:
    """One row of the theory's table: a place's cycle for ``n`` trains, and its rates."""
    return {
        "station": place,
        "kind": kind,
        "position_m": round(position_m, 3),
        "cycle_s": round(cycle_s, 3),
        "trains_per_cycle": n,
        "trains_per_h": round(n * 3600.0 / cycle_s, 3),
        "convoys_per_h": round(3600.0 / cycle_s, 3),
        "within_convoy_s": round(within_s, 3),
        "binding": binding,
    }


def _station_rows(line: Line, mode: str, signalling: str, stations=None) -> list[dict]:
    rows = []
    for st in line.stations:
        if stations is not None and st.id not in stations:
            continue
        within = math.nan
        if mode in ("fixed_block", "moving_block") or line.convoy_size < 2:
            moving = mode == "moving_block" or (
                mode == "virtual_coupling" and signalling == "moving_block"
            )
            cycle, binding = independent_cycle(line, st, moving)
            n = 1
        else:
            n = line.convoy_size
            moving = signalling == "moving_block"
            passes = _simulate_vc(line, st, n, line.station_policy, moving)
            leaders = [c[0] for c in passes if not math.isnan(c[0])]
            cycle = _steady_interval(leaders, 2)  # two convoys may share a platform
            last = passes[-1]
            within = float(np.mean(np.diff(last))) if not np.isnan(last).any() else math.nan
            if _origin(line, st):
                entry = "insertion of the convoy at departPos"
            else:
                entry = f"{signalling.replace('_', ' ')} between convoys"
            if line.station_policy == "convoy":
                binding = (
                    f"{entry} + one dwell {st.dwell_s:g} s for {n} trains + clearing {n} trains"
                )
            else:
                binding = f"{entry} + {n} sequential dwells of {st.dwell_s:g} s"
        rows.append(_row(st.id, "station", st.end, cycle, n, within, binding))
    return rows


def bottleneck(table) -> dict:
    """The place (station or turnback) with the fewest trains per hour: the line's capacity
    in saturation. A turnback tied with a station (a terminal platform on the reversing
    track has the turnback's cycle) is named."""
    low = table["trains_per_h"].min()
    tied = table[table["trains_per_h"] <= low + 1e-9]
    turnbacks = tied[tied["kind"] == "turnback"] if "kind" in tied else tied.iloc[:0]
    row = (turnbacks if len(turnbacks) else tied).iloc[0]
    return {
        "station": row["station"],
        "kind": row.get("kind", "station"),
        "trains_per_h": float(row["trains_per_h"]),
        "convoys_per_h": float(row["convoys_per_h"]),
        "cycle_s": float(row["cycle_s"]),
        "binding": row["binding"],
    }


if __name__ == "__main__":  # child entry point of vc_traci.studies.compare.theory_in_child
    import json
    import sys

    from .isolation import exit_with_parent

    exit_with_parent()  # a killed compare leaves no theory going on behind it
    print(json.dumps(station_headways(*sys.argv[1:4]).to_dict("records")))
