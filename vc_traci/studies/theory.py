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

Virtual coupling: see :func:`station_headways` (mode ``virtual_coupling``).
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
GRAVITY = 9.80665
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
    n = math.floor(0.5 - ((t + (math.sqrt(s * s + 4.0 * (s * (2.0 * g / b - t) + t * t))) * -0.5) / s))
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
    d0_m: float = 10.0
    station_policy: str = "convoy"
    convoy_size: int = 1
    followers: dict = field(default_factory=dict)  # VC follower parameters (SB, EB, ...)

    def limit_at(self, s: float) -> float:
        for a, b, v in self.limits:
            if a <= s < b:
                return v
        return self.limits[-1][2]

    def limit_over(self, rear: float, front: float) -> float:
        """Lowest limit over [rear, front] (the whole train)."""
        out = math.inf
        for a, b, v in self.limits:
            if b > rear and a <= front:
                out = min(out, v)
        return out


def _sumocfg_files(folder: Path) -> tuple[Path, list[Path], list[Path]]:
    from ..config import load_scenario, read_sumocfg

    scenario = load_scenario(folder)
    files = read_sumocfg(scenario.sumocfg, str(scenario.config_file))
    return (
        files["net-file"][0],
        list(files.get("route-files", [])),
        list(files.get("additional-files", [])),
    )


def read_line(folder: str | Path) -> Line:
    """Read route, platforms, signals, limits, dwell and the vType from a scenario folder."""
    import sumolib

    from ..config import load_scenario

    folder = Path(folder)
    scenario = load_scenario(folder)
    net_file, route_files, add_files = _sumocfg_files(folder)
    net = sumolib.net.readNet(str(net_file), withInternal=True)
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

    starts: dict[str, float] = {}
    limits: list[tuple[float, float, float]] = []
    signals: list[float] = []
    signal_ids: list[str] = []
    s = 0.0
    for i, eid in enumerate(edges):
        edge = net.getEdge(eid)
        lane = edge.getLane(0)
        starts[eid] = s
        limits.append((s, s + lane.getLength(), lane.getSpeed()))
        s += lane.getLength()
        node = edge.getToNode()
        if node.getType() == "rail_signal":
            signals.append(s)
            signal_ids.append(node.getID())
        if i + 1 < len(edges):
            nxt = net.getEdge(edges[i + 1])
            for conn in edge.getConnections(nxt):
                via = conn.getViaLaneID()
                while via:
                    vl = net.getLane(via)
                    limits.append((s, s + vl.getLength(), vl.getSpeed()))
                    s += vl.getLength()
                    outs = vl.getOutgoing()
                    via = outs[0].getViaLaneID() if outs else ""
                break
    stops = {}
    for p in add_files:
        root = ET.parse(p).getroot()
        for tag in ("trainStop", "busStop"):
            for st in root.iter(tag):
                lane = st.get("lane")
                eid = lane.rsplit("_", 1)[0]
                if eid in starts:
                    stops[st.get("id")] = (
                        starts[eid] + float(st.get("startPos", 0.0)),
                        starts[eid] + float(st.get("endPos")),
                    )
    dwell = {}
    for stop in first.iter("stop"):
        sid = stop.get("busStop") or stop.get("trainStop")
        if sid in stops:
            dwell[sid] = float(stop.get("duration", 0.0))
    stations = sorted(
        (Station(sid, a, b, dwell.get(sid, 0.0)) for sid, (a, b) in stops.items() if sid in dwell),
        key=lambda st: st.end,
    )
    dep = first.get("departPos", "0")
    depart_edge = edges[0]
    depart_pos = starts[depart_edge] + float(dep)
    size = max((len(c) for c in scenario.convoys), default=1)
    tp = scenario.train_for(first.get("type"))
    return Line(
        length=s,
        signals=signals,
        signal_ids=signal_ids,
        limits=limits,
        stations=stations,
        depart_pos=depart_pos,
        step_s=scenario.step_length_s,
        physics=physics,
        d0_m=scenario.controller.d0_m,
        station_policy=scenario.station_policy,
        convoy_size=size,
        followers={"sb": tp.service_brake, "eb": tp.emergency_brake, "params": tp},
    )


def platform_capacity(start: float, end: float, length: float, min_gap: float) -> int:
    """Trains that queue into a platform under moving block (MSStoppingPlace::fits)."""
    n, pos = 1, end - length  # the first train stops at the end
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
    stop_pos: float | None = None


def _simulate_station(
    line: Line,
    st: Station,
    moving: bool,
    n_trains: int = 7,
    length_m: float | None = None,
    dwell_s: float | None = None,
    t_max: float = 3000.0,
) -> tuple[list[float], list[_Train]]:
    """Pass times at ``st`` of ``n_trains`` queued trains; returns (times, trains)."""
    ph = line.physics
    dt = line.step_s
    length = ph.length_m if length_m is None else length_m
    dwell = st.dwell_s if dwell_s is None else dwell_s
    line_x = st.end + PASS_BEYOND_M
    sig = np.array(line.signals)
    # Section: entry two signals before the platform's home signal (fixed block) or 1.5 km
    # before the platform (moving block); the origin station: insertion at departPos.
    home = int(np.searchsorted(sig, st.start, side="right")) - 1  # last signal before start
    origin = st.start <= line.depart_pos <= st.end + POSITION_EPS
    if origin:
        entry = line.depart_pos
    elif moving:
        entry = max(st.start - 1500.0, 0.0)
    else:
        entry = sig[home - 2] - STOPLINE_GAP_M if home >= 2 else 0.0
    first_sig = sig[int(np.searchsorted(sig, entry, side="left"))] if len(sig) else math.inf

    def room(last: _Train) -> bool:
        rear = last.x - length
        if origin and not moving:
            return rear > first_sig  # the insertion block must be free
        return rear - ph.min_gap_m > entry + (0.0 if origin else 1.0)

    trains: list[_Train] = []
    pending = n_trains
    t = 0.0
    stopped_rears: dict[int, float] = {}

    def block_of(x: float) -> int:
        return int(np.searchsorted(sig, x, side="left"))  # block b = (sig[b-1], sig[b]]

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
            for a, b, lim in line.limits:
                if a > tr.x and lim < vn:
                    d = a - tr.x
                    if d > 2000:
                        break
                    vn = min(vn, ph.free_speed(d, lim, dt))
            # the station stop
            if not tr.done_stop:
                if moving:
                    rears = [r for j, r in stopped_rears.items() if j != i]
                    target = st.end
                    if rears:
                        cand = min(rears) - ph.min_gap_m
                        target = cand if cand < st.end else st.end
                        if tr.x > cand and tr.x <= st.end:  # already halted past it
                            target = tr.x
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
                        upper = sig[nb] if nb < len(sig) else math.inf
                        occupied = pred.x > s_pos and rear < upper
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
            ):
                # SUMO: the first movement comes ``duration`` after the arrival step
                tr.dwell_left = dwell - dt
                tr.stop_pos = tr.x
                stopped_rears[i] = tr.x - length
        for i in list(stopped_rears):
            if trains[i].done_stop:
                del stopped_rears[i]
        if not pending and trains[-1].passed is not None:
            break
    return [tr.passed for tr in trains], trains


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
    origin = st.start <= line.depart_pos <= st.end + POSITION_EPS
    waited = sorted(trains[-2].waited_at)
    sig = np.array(line.signals)
    if origin:
        what = "insertion at departPos after the block is free" if not moving else (
            "insertion at departPos minGap behind the previous train"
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
