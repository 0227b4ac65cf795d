"""VirtualCouplingListener: hands convoy followers to the HOCBF controller inside SUMO.

Usable in any libsumo/TraCI script, as SUMO's platooning plugin simpla is::

    import libsumo as traci                     # or: import traci
    from vc_traci import VirtualCouplingListener, load_scenario

    scenario = load_scenario("metro_line")      # a shipped scenario, or any folder
    traci.start(["sumo", "-c", str(scenario.sumocfg), "--time-to-teleport", "-1"])
    vc = VirtualCouplingListener(traci, scenario)
    traci.addStepListener(vc)
    while traci.simulation.getMinExpectedNumber() > 0:
        traci.simulationStep()                  # vc.step runs after every step

Each step, after SUMO has moved: read every tracked vehicle through subscriptions, send each
predecessor's packet (p, v, a) through the T2T channel, solve all followers' QPs in one batch,
integrate the force through the Davis model (1)-(2) with SUMO's Euler update and command the
new speed with ``setSpeed`` under speed mode 0 (every check off: SUMO then applies exactly the
commanded speed in the next step, ignoring signals, leaders and stops). Leaders stay with SUMO
(Rail model, stops, signals). A follower whose predecessor has left the network follows a
virtual stopped train just beyond the end of its route, so it runs out and leaves too.
"""

from __future__ import annotations

import logging
import operator
import time

import numpy as np
from traci.step import StepListener

from ..config import Scenario
from ..control import kernel, spacing, train
from ..control.channel import DelayEpisode, DelayEpisodes, T2TChannel
from ..control.controller import ControlOutput, FollowerController
from ..control.follower_step import FollowerStep
from ..control.speed_limits import SpeedProfile
from ..control.stopping import StationStops
from ..errors import ConfigError
from . import kernels as rk
from . import vehicle_io
from .routes import RouteGeometry, padded, shifted, widen

_log = logging.getLogger(__name__)
INVALID = -1073741824.0  # SUMO's INVALID_DOUBLE_VALUE (libsumo.INVALID_DOUBLE_VALUE)

SPEED_MODE_COMMANDED = (
    0  # bits 0-4 off: no safe speed, accel/decel limits, right of way, red lights
)
VIRTUAL_STOP_MARGIN_M = 1.0  # virtual stopped predecessor: rear d0 + this beyond route end
SPEED_CURVE_FRACTION = 0.9  # braking curves to lower limits at 0.9 SB: slack for the step
# Ten well-separated colours (matplotlib's tab10), RGBA 0-255, cycled over convoys.
CONVOY_COLOURS = (
    (31, 119, 180, 255),
    (255, 127, 14, 255),
    (44, 160, 44, 255),
    (214, 39, 40, 255),
    (148, 103, 189, 255),
    (140, 86, 75, 255),
    (227, 119, 194, 255),
    (127, 127, 127, 255),
    (188, 189, 34, 255),
    (23, 190, 207, 255),
)
ENTRY_TOLERANCE_M = 1e-6  # rounding of departPos sums (fronts d0 apart)
STOP_LINE_M = 1.0  # SUMO stops a train this far before a red signal
LEADER_LOOKAHEAD_M = 500.0  # how far ahead a follower looks for trains that are not its own
# couplings.csv: one row per coupling or decoupling (time [s], position along the follower's
# route [m] in the frame of its route at that time).
COUPLING_COLUMNS = ["time", "event", "follower", "predecessor", "edge", "position", "reason"]
COUPLING_MARGIN_M = 1.0  # a train couples only when its gap exceeds the RBD (5) by this
RELEASE_MARGIN_M = 30.0  # a diverging follower is released this much before it must brake
LEFT_ELSEWHERE_M = 50.0  # a predecessor leaving farther than this before its follower's end
OPENING_ZONE_M = 1500.0  # before a release the follower opens the gap to SUMO's own following
SUMO_RAIL_FOLLOW_MARGIN_M = 50.0  # MSCFModel_Rail::followSpeed: margin behind a train >= 30 km/h
# Devices that change a vehicle's route during the run (``has.<device>.device``).
ROUTING_DEVICES = ("rerouting", "taxi")
ROUTE_CHECK_STEPS = 10  # every vehicle's route read at least this often (routes_can_change off)
SPEED_MODE_SUMO = 31  # SUMO's default: safe speed, limits, right of way, signals
# Rail signal states that let a train pass (SUMO: G/g green, O/o off).
PROCEED_STATES = "GgOo"
FEW_PAIRS = 32  # _signal_red_pairs: up to this many pairs, a Python loop (measured faster)
FEW_ROWS = 16  # accel_of: up to this many vehicles, SUMO's getters cost less than the arrays
_PROCEEDS = np.zeros(256, dtype=bool)  # by character code
_PROCEEDS[[ord(c) for c in PROCEED_STATES]] = True
# SUMO options that would let SUMO teleport a waiting train (a positive value enables them).
TELEPORT_OPTIONS = (
    "time-to-teleport",
    "time-to-teleport.highways",
    "time-to-teleport.bidi",
    "time-to-teleport.railsignal-deadlock",
)


def release_distance_m(speed_mps, service_brake_mps2, dt_s: float):
    """How far ahead [m] a follower must be released to stop at SB before a point: its SB
    braking distance, two steps of travel and ``RELEASE_MARGIN_M`` (vectorised)."""
    return speed_mps**2 / (2.0 * service_brake_mps2) + 2.0 * speed_mps * dt_s + RELEASE_MARGIN_M


def _check_no_teleports(api, source: str | None = None) -> None:
    """Followers under control must never be teleported: SUMO teleports a train that waits
    longer than time-to-teleport (300 s by default), e.g. one standing behind a predecessor
    with a long dwell, and would put it ahead of its predecessor."""
    for option in TELEPORT_OPTIONS:
        try:
            value = float(api.simulation.getOption(option))
        except (ValueError, api.TraCIException):
            continue
        if value > 0:
            raise ConfigError(
                option,
                f"is {value:g} s: SUMO would teleport a VC follower that waits that long behind "
                f"its predecessor; start SUMO with --{option} -1 (vc_traci run does)",
                source,
            )


class _Rows:
    """vid -> row of the listener's tracked arrays. Rows follow departure order, so the
    departure numbers are sorted and a lookup is a binary search: nothing to rebuild when
    vehicles come or go."""

    def __init__(self, listener):
        self._vc = listener

    def get(self, vid: str, default=None):
        seq = self._vc._seq_of.get(vid)
        if seq is None:
            return default
        order = self._vc._seq
        i = int(np.searchsorted(order, seq))
        return i if i < len(order) and order[i] == seq else default

    def __getitem__(self, vid: str) -> int:
        i = self.get(vid)
        if i is None:
            raise KeyError(vid)
        return i

    def __contains__(self, vid: str) -> bool:
        return self.get(vid) is not None


# The follower arrays: name -> (dtype, padding of a 2-D column, or None for a 1-D one).
FOLLOWER_COLUMNS = {
    "f_seq": (np.int64, None),
    "p_seq": (np.int64, None),
    "max_speed": (float, None),
    "min_gap": (float, None),
    "pred_id": (object, None),
    "same_route": (bool, None),
    "simple": (bool, None),
    "virtual_front": (float, None),
    "gone0": (float, None),
    "gone1": (float, None),
    "gone2": (float, None),
    "pred_length": (float, None),
    "pred_eb": (float, None),
    **{name: (float, None) for name in train.TrainArrays._fields},
    "lim_start": (float, np.inf),
    "lim_value": (float, 0.0),
    "sig_coord": (float, np.inf),
    "sig_pair": (np.int64, -1),
    "sig_merge": (bool, False),
}


def _empty_columns() -> dict:
    return {
        k: np.zeros((0, 1) if pad is not None else 0, dtype=dt)
        for k, (dt, pad) in FOLLOWER_COLUMNS.items()
    }


def _padded_block(values: list, name: str, width: int) -> np.ndarray:
    dtype, pad = FOLLOWER_COLUMNS[name]
    block = np.full((len(values), width), pad, dtype=dtype)
    for i, v in enumerate(values):
        block[i, : len(v)] = v
    return block


def _append_rows(cols: dict, rows: list[dict]) -> None:
    """Append follower rows (dicts from ``_follower_row``) to the columns, in place."""
    for name, (dtype, pad) in FOLLOWER_COLUMNS.items():
        values = [r[name] for r in rows]
        if pad is None:
            block = np.array(values, dtype=dtype)
            if dtype is object:  # np.array would split sequences; ids are strings
                block = np.empty(len(values), dtype=object)
                block[:] = values
            cols[name] = np.concatenate([cols[name], block])
        else:
            width = max([cols[name].shape[1]] + [len(v) for v in values])
            cols[name] = np.concatenate(
                [widen(cols[name], width, pad), _padded_block(values, name, width)]
            )


def _set_row(cols: dict, j: int, row: dict) -> None:
    """Replace follower row ``j`` of the columns, in place (widening padded ones)."""
    for name, (_, pad) in FOLLOWER_COLUMNS.items():
        if pad is None:
            cols[name][j] = row[name]
        else:
            width = max(cols[name].shape[1], len(row[name]))
            cols[name] = widen(cols[name], width, pad)
            cols[name][j] = _padded_block([row[name]], name, width)[0]


class VirtualCouplingListener(StepListener):
    """A TraCI step listener running every VC follower of ``scenario`` in one batch.

    With ``control=False`` it only tracks vehicles (the ``--no-vc`` baseline uses the same
    reads, so timings compare like with like). ``delay_model`` replaces the scenario's delay
    episodes by any model of :mod:`vc_traci.control.channel` (links: followers in handover order).
    With ``control=True`` SUMO must run without teleports (``--time-to-teleport -1``).

    How it runs, not what it computes (the results are the same): ``io`` reads SUMO through
    plain getters (``auto`` on libsumo) or subscriptions (``auto`` on traci);
    ``compiled=False`` runs the numpy reference of the control step instead of
    :mod:`vc_traci.control.kernel`; ``resend_every_step`` sends every follower's speed every
    step instead of only when it changed (SUMO holds a command until it is changed).
    """

    @property
    def infeasible_steps(self) -> int:
        return self.follower_step.infeasible_steps

    @property
    def ride(self):
        """Followers' ride record: max deceleration, steps beyond SB, max jerk."""
        return self.follower_step.ride

    def __init__(
        self,
        api,
        scenario: Scenario,
        control: bool = True,
        delay_model=None,
        colour_convoys: bool = False,
        io: str = "auto",
        compiled: bool | None = None,
        resend_every_step: bool = False,
        routes_can_change: bool = True,
    ):
        super().__init__()
        self.api = api
        self.scenario = scenario
        self.control = control
        self.dt_s = api.simulation.getDeltaT()
        self.geometry = RouteGeometry(api)
        self._c = vehicle_io.constants(api)
        self.io = vehicle_io.make_reader(api, io)
        if control:
            _check_no_teleports(api, str(scenario.sumocfg))
        # sumo-gui: every train of a convoy in its convoy's colour (the view's "given colour").
        self._colour_of = {}
        if colour_convoys:
            for k, convoy in enumerate(scenario.convoys):
                for t in convoy:
                    self._colour_of[t] = CONVOY_COLOURS[k % len(CONVOY_COLOURS)]
        self.predecessor_of = scenario.predecessor
        # A predecessor that has left the network: its last state (position, speed, time).
        self.gone: dict[str, tuple[float, float, float]] = {}
        # Tracked vehicles (all on the network) and their static data.
        self.ids: list[str] = []
        self.base_m: dict[str, float] = {}  # depart lane position
        self.max_speed: dict[str, float] = {}  # vType maxSpeed [m/s]
        self.min_gap: dict[str, float] = {}  # vType minGap [m] (SUMO's leader gap excludes it)
        self.train_of: dict[str, train.TrainParams] = {}  # by vehicle, from its vType (kept)
        self.route_info: dict[str, dict] = {}
        # Followers under control, in link order.
        self.followers: list[str] = []
        self.handed_over: set[str] = set()
        # Sequential station policy: each follower's own stops (stop point [m], dwell [s]).
        self.stop_plan: dict[str, list[tuple[float, float]]] = {}
        self.stop_ids: dict[str, list[tuple[str, float]]] = {}  # (station, dwell) still ahead
        self.route_id_of: dict[str, str] = {}
        self.route_index_of: dict[str, int] = {}  # at departure (a rerouter may keep the id)
        self._route_ids: list[str] = []  # per row, as last read
        self._route_index = np.zeros(0)
        # Route changes are looked for in every vehicle's route id and index each step, unless
        # the loop's owner knows that only SUMO can change routes and nothing on the network
        # does (no rerouters): then only the vehicles of ``_route_watch`` are read each step
        # (a rerouting or taxi device, a route this listener set) and every vehicle each
        # ROUTE_CHECK_STEPS, a check that counts a change elsewhere in
        # ``unexpected_route_changes`` (and handles it, late).
        self.routes_can_change = routes_can_change
        self._route_watch: set[str] = set()
        self._route_rows_key: tuple | None = None
        self._route_rows = np.zeros(0, dtype=np.int64)
        self._route_watch_ids: list[str] = []
        self._reads = 0
        self.unexpected_route_changes = 0
        # Rows of the tracked arrays follow departure order: each vehicle's departure number
        # (``_seq_of``) makes ``row_of`` a binary search over ``_seq``, with nothing to rebuild
        # when vehicles come or go.
        self._seq_of: dict[str, int] = {}
        self._next_seq = 0
        self._seq = np.zeros(0, dtype=np.int64)
        self.base = np.zeros(0)
        self.row_of = _Rows(self)
        self.rows_version = 0  # tracked rows changed (arrivals, departures)
        self.rows_change: tuple | None = None  # (kept rows mask, vehicles appended) of the last
        self.route_version = 0  # a tracked vehicle's route changed
        self.rerouted: list[str] = []  # ... these, at route_version
        # Followers whose row changes in place (a new route, its predecessor came or went),
        # and those handed over or dropped since the last rebuild.
        self._dirty: set[str] = set()
        self._added: list[str] = []
        self._dropped: set[str] = set()
        self.follower_of: dict[str, str] = {}  # predecessor -> its follower (one at most)
        self._pair_index: dict[tuple[str, int], int] = {}  # (signal, link) -> index, append-only
        self._sig_pairs: list[tuple[str, int]] = []
        self._pair_signal = self._pair_link = np.zeros(0, dtype=np.int64)  # per pair
        self._signal_names: list[str] = []
        # Couplings and decouplings: (time [s], event, follower, predecessor, edge, position [m]).
        self.coupling_events: list[tuple] = []
        self._subscribed_signals: set[str] = set()
        self._offsets_dirty = True
        self._to_release: set[str] = set()  # followers whose predecessor left elsewhere
        self._dynamic = control and scenario.coupling.mode == "dynamic"
        self._next_coupling_check = 0.0
        self.p_offset = np.zeros(0)  # predecessor position in its follower's route frame - own
        self._cross = np.zeros(0, dtype=bool)  # followers on another route than their predecessor
        self.release_at = np.zeros(0)  # follower coordinate of the signal before a divergence
        self.stops: StationStops | None = None
        self._stop_followers: list[str] = []
        # Followers that keep their own timetabled dwell under the ``convoy`` policy: those
        # coupled dynamically (a static convoy is timetabled as one unit and dwells as one).
        self._own_dwell: set[str] = set()
        self._stop_state: dict[str, tuple[int, float]] = {}
        episodes = [DelayEpisode(0, d.start_s, d.tau_s, d.end_s) for d in scenario.delays]
        self._delay_model = delay_model
        channel = T2TChannel(
            0, self.dt_s, delay_model if delay_model is not None else DelayEpisodes(episodes)
        )
        controller = FollowerController(scenario.controller, train.TrainArrays.stack([]), [], [])
        self.follower_step = FollowerStep(controller, channel, compiled=compiled)
        self._compiled = self.follower_step.compiled
        self.channel, self.controller = channel, controller
        self.membership_version = 0
        # Cost counters (benchmarks): follower-steps controlled, steps with vehicles coming or
        # going and the wall time [s] their bookkeeping took.
        self.follower_steps = 0
        self.membership_events = 0
        self.membership_wall_s = 0.0
        self.last_output: ControlOutput | None = None
        self.last_rx = None
        self.last_command_mps = np.zeros(0)
        self._sent_mps = np.zeros(0)
        self._resend: set[str] = set()  # followers whose command SUMO dropped
        self._resend_every_step = resend_every_step
        self.time_s = 0.0
        self.position = self.speed = np.zeros(0)
        # Speeds of the last read, in the current rows, if it was one step ago (accel_of).
        self._speed_prev: np.ndarray | None = None
        self._speed_before: np.ndarray | None = None  # ... set by a membership change
        self._read_at_s = -np.inf
        self._invalid = np.zeros(0, dtype=bool)
        self._any_invalid = False
        # Vehicles whose SUMO leader is read each step: every train ever handed over (a
        # subscription, once made, keeps reporting; the getters mirror that exactly, and
        # SUMO's state after a step depends on which leaders were asked for). The followers
        # come first, in follower order; what was read, and for which followers.
        self._leader_watch: set[str] = set()
        self._leader_ids: list[str] = []
        self._leader_rows: list[int] = []
        self._leads: list = []
        self._leads_ids: list[str] = []
        self._leads_followers: list[str] = []
        self._leader_of: dict | None = {}
        self._f_cols = _empty_columns()
        self._follower_set: set[str] = set()
        self._delay_followers = {d.follower for d in scenario.delays}
        self._rebuild_arrays()

    # --- membership -----------------------------------------------------------------------
    def _on_departed(self, vid: str) -> None:
        api = self.api
        self.io.track(vid)
        self.ids.append(vid)
        self._seq_of[vid] = self._next_seq
        self._next_seq += 1
        self.route_info[vid] = self.geometry.route(tuple(api.vehicle.getRoute(vid)))
        if vid in self.follower_of:  # its follower now has a predecessor on the network
            self._dirty.add(self.follower_of[vid])
        self.route_id_of[vid] = api.vehicle.getRouteID(vid)
        if not self.routes_can_change and any(
            api.vehicle.getParameter(vid, f"has.{device}.device") == "true"
            for device in ROUTING_DEVICES
        ):
            self._route_watch.add(vid)
        # Route coordinate at departure (the odometer starts at 0 there): the start of the
        # departure edge along the route (departEdge may be a later one) + the lane position.
        index = self.route_index_of[vid] = api.vehicle.getRouteIndex(vid)
        starts = self.route_info[vid]["index_start"]
        edge_start = starts[index] if 0 <= index < len(starts) else 0.0
        self.base_m[vid] = edge_start + api.vehicle.getLanePosition(vid)
        self.max_speed[vid] = api.vehicle.getMaxSpeed(vid)
        self.min_gap[vid] = api.vehicle.getMinGap(vid)
        if vid in self._colour_of:
            api.vehicle.setColor(vid, self._colour_of[vid])
        vtype = api.vehicle.getTypeID(vid)
        self.train_of[vid] = self.scenario.train_for(vtype)
        if self.control and vid in self.predecessor_of:
            length, expected = api.vehicle.getLength(vid), self.train_of[vid].length_m
            if abs(length - expected) > 1e-6:
                raise ConfigError(
                    f"trains.{vtype}.length_m"
                    if vtype in self.scenario.trains
                    else "train.length_m",
                    f"{expected} m but SUMO's vehicle {vid!r} (vType {vtype!r}) is {length} m long",
                    str(self.scenario.config_file),
                )
            self._check_entry(vid)
            self._hand_over(vid, self.base_m[vid])

    def _hand_over(self, vid: str, position_m: float) -> None:
        """Put a train under the controller: speed mode 0 (SUMO applies the commanded speed
        exactly; its stops would override setSpeed, so the controller owns dwelling), its
        remaining stops kept as the plan, the train ahead watched for the authority."""
        api = self.api
        api.vehicle.setSpeedMode(vid, SPEED_MODE_COMMANDED)
        points = self._stop_points(vid)
        self.stop_ids[vid] = [
            (st.stoppingPlaceID, st.duration)
            for st in api.vehicle.getStops(vid)
            if st.stoppingPlaceID in points and points[st.stoppingPlaceID] > position_m
        ]
        self.stop_plan[vid] = self._plan(vid, self.stop_ids[vid])
        self.io.watch_leader(vid, LEADER_LOOKAHEAD_M)
        self._leader_watch.add(vid)
        self._added.append(vid)
        self._dropped.discard(vid)
        self.follower_of[self.predecessor_of[vid]] = vid
        self._remove_sumo_stops(vid)
        self.handed_over.add(vid)

    def _stop_points(self, vid: str) -> dict[str, float]:
        """Stop point (platform end) of each station on vid's route [m in its frame]."""
        return {sid: end for sid, _, end in self.route_info[vid]["stations"]}

    def _plan(self, vid: str, stops: list[tuple[str, float]]) -> list[tuple[float, float, float]]:
        """(stop point, dwell [s], platform start) [m in vid's route frame] of ``stops``."""
        at = {sid: (a, b) for sid, a, b in self.route_info[vid]["stations"]}
        return [(at[sid][1], d, at[sid][0]) for sid, d in stops]

    def _rebuild_arrays(self) -> None:
        """Bring the follower arrays up to date after followers were handed over or dropped,
        rerouted, or their predecessors came or went. Rows of kept followers are kept (numpy
        takes), only new and changed followers' rows are computed, so the cost does not grow
        with the number of trains (the stop table of the ``sequential`` policy is the
        exception: rebuilt whole, it is small)."""
        old_followers = self.followers
        dropped = self._dropped | {f for f in self._added if f not in self.handed_over}
        if dropped:
            gone_seq = np.fromiter((self._seq_of[f] for f in dropped), np.int64, len(dropped))
            keep = ~np.isin(self._f_cols["f_seq"], gone_seq)
        else:
            keep = np.ones(len(old_followers), dtype=bool)
        current = self._follower_set - dropped
        added = [
            f for f in dict.fromkeys(self._added) if f in self.handed_over and f not in current
        ]
        self._added, self._dropped = [], set()
        kept = np.flatnonzero(keep)
        self.follower_step.resize(kept, len(added))
        # The speed each follower was last commanded (SUMO holds it); NaN: none yet.
        self._sent_mps = np.concatenate([self._sent_mps[kept], np.full(len(added), np.nan)])
        if len(kept) != len(old_followers):
            self.followers = [old_followers[j] for j in kept.tolist()]
        else:
            self.followers = list(old_followers)
        self.followers += added
        self._follower_set = current | set(added)
        self.p_offset = np.concatenate([self.p_offset[kept], np.zeros(len(added))])
        cols = self._f_cols = {k: v[kept] for k, v in self._f_cols.items()}
        new = set(added)
        dirty = [f for f in self._dirty if f in self._follower_set and f not in new]
        self._dirty = set()
        for f in dirty:
            _set_row(cols, self.followers.index(f), self._follower_row(f))
        if added:
            _append_rows(cols, [self._follower_row(f) for f in added])
        self._leader_ids = self.followers + list(self._leader_watch - self._follower_set)
        if self.io.subscribes:
            self._leader_rows = [self.row_of[v] for v in self._leader_ids]
        self._derive_follower_arrays()

    def _follower_row(self, f: str) -> dict:
        """Everything about follower ``f`` that changes only with its route, its predecessor
        or the predecessor's route: one row of the follower arrays."""
        info, pred = self.route_info[f], self.predecessor_of[f]
        pred_info = self.route_info.get(pred)
        ft, pt = self.train_of[f], self._train_of_id(pred)
        signals = info["signals"]
        pair_index = self._pair_index
        for _, t, k in signals:
            if (t, int(k)) not in pair_index:
                pair_index[(t, int(k))] = len(self._sig_pairs)
                self._sig_pairs.append((t, int(k)))
                if t not in self._subscribed_signals:
                    self.io.watch_signal(t)
                    self._subscribed_signals.add(t)
        merges = self.geometry.merge_signals
        gone = self.gone.get(pred, (np.nan,) * 3)
        row = {
            "f_seq": self._seq_of[f],
            "p_seq": self._seq_of[pred] if pred in self.row_of else -1,
            "max_speed": self.max_speed[f],
            "min_gap": self.min_gap[f],
            "pred_id": pred,
            "same_route": pred_info is info,
            # One route that passes no edge twice: one frame, offset 0 (``_update_paths``).
            "simple": pred_info is info and not info["repeats"],
            # A predecessor that has left the network keeps running, as far as its follower
            # knows, at the speed it left with (at least standing beyond the end of the
            # follower's route): the follower runs out behind it without braking for a phantom
            # stop.
            "virtual_front": info["end"]
            + self.scenario.controller.d0_m
            + VIRTUAL_STOP_MARGIN_M
            + pt.length_m,
            "gone0": gone[0],
            "gone1": gone[1],
            "gone2": gone[2],
            "pred_length": pt.length_m,
            "pred_eb": pt.emergency_brake,
            "lim_start": [a for a, _ in info["limits"]],
            "lim_value": [b for _, b in info["limits"]],
            "sig_coord": [c for c, _, _ in signals],
            "sig_pair": [pair_index[(t, int(k))] for _, t, k in signals],
            "sig_merge": [(t, int(k)) in merges for _, t, k in signals],
        }
        for name in train.TrainArrays._fields:
            row[name] = getattr(ft, name)
        return row

    def _derive_follower_arrays(self) -> None:
        """The arrays the step uses, from the follower columns (numpy only)."""
        cols, n = self._f_cols, len(self.followers)
        self.follower_max_speed = cols["max_speed"]
        self._f_min_gap = cols["min_gap"]
        self._pred_ids = cols["pred_id"]
        self._pred_id_list = self._pred_ids.tolist()
        self._simple = cols["simple"]
        self._same_route = cols["same_route"]
        self.virtual_front = cols["virtual_front"]
        self.gone_state = np.vstack([cols["gone0"], cols["gone1"], cols["gone2"]])
        self.has_left = np.isfinite(self.gone_state[0])
        self.f_rows = self._rows_of_seq(cols["f_seq"])
        self.p_rows = self._rows_of_seq(cols["p_seq"])
        self._all_real = bool(np.all(self.p_rows >= 0)) and len(self.ids) > 0
        self._pred_list = [self.ids[r] for r in self.p_rows.tolist()] if self._all_real else []
        if self._delay_model is None:
            link_of = {f: j for j, f in enumerate(self.followers) if f in self._delay_followers}
            self.channel.set_delays(
                DelayEpisodes(
                    [
                        DelayEpisode(link_of[d.follower], d.start_s, d.tau_s, d.end_s)
                        for d in self.scenario.delays
                        if d.follower in link_of
                    ]
                )
            )
        self.speed_profile = SpeedProfile(cols["lim_start"], cols["lim_value"])
        self.sig_coord, self.sig_pair, self.sig_merge = (
            cols["sig_coord"],
            cols["sig_pair"],
            cols["sig_merge"],
        )
        # The predecessor's index among the followers (-1: it is not one).
        inverse = np.full(len(self.ids) + 1, -1, dtype=int)
        inverse[self.f_rows] = np.arange(n)
        self._pred_follower = np.where(self.p_rows >= 0, inverse[self.p_rows], -1)
        self._chained = self._pred_follower >= 0
        # Followers between a follower and its convoy's leader, at most (the chain's depth).
        depth, link = 0, np.where(self._chained, self._pred_follower, -1)
        while (link >= 0).any() and depth < n:
            depth += 1
            link = np.where(link >= 0, self._pred_follower[np.maximum(link, 0)], -1)
        self._chain_depth = depth
        self._offsets_dirty = True
        self._offset_any = False
        self._cross = np.zeros(n, dtype=bool)
        self.release_at = np.full(n, np.inf)
        self.diverge_at = self.release_at.copy()  # follower coordinate where the paths part
        self._any_cross = self._any_release = self._any_diverge = False
        self._track_limit = None
        self._sig_work = None  # candidate / passed masks of the compiled authority, reused
        # Heterogeneous convoys: every follower and predecessor has its own vType's physics.
        self.follower_params = train.TrainArrays(*(cols[k] for k in train.TrainArrays._fields))
        # Only signals within the braking reach at maximum speed can bind a step [m].
        b = self._curve_decel = SPEED_CURVE_FRACTION * self.follower_params.service_brake
        v_max = self.follower_max_speed
        self._signal_reach = v_max * v_max / (2.0 * b) + 2.0 * v_max * self.dt_s + STOP_LINE_M
        self.pred_length_m = cols["pred_length"]
        self.pred_emergency_brake = cols["pred_eb"]
        self.controller.set_followers(
            self.follower_params, self.pred_length_m, self.pred_emergency_brake
        )
        if self.control and (self.scenario.station_policy == "sequential" or self._own_dwell):
            self._rebuild_stops()
        else:
            self.stops = None
        self.membership_version += 1

    def _rows_of_seq(self, seq: np.ndarray) -> np.ndarray:
        """Rows of the tracked vehicles with departure numbers ``seq`` (-1: not tracked)."""
        at = np.searchsorted(self._seq, seq)
        ok = (seq >= 0) & (at < len(self._seq))
        ok[ok] = self._seq[at[ok]] == seq[ok]
        return np.where(ok, at, -1)

    def _signal_red(self, candidates: np.ndarray) -> np.ndarray:
        """Per distinct (signal, link) pair: does it stop a train now? (plus a False pad).
        Only the pairs of ``candidates`` (a mask over ``sig_pair``) are read; the others are
        False."""
        if not self._sig_pairs:
            return np.zeros(1, dtype=bool)
        wanted = np.unique(self.sig_pair[candidates])
        return self._signal_red_pairs(wanted[wanted >= 0])

    def _signal_red_pairs(self, wanted: np.ndarray) -> np.ndarray:
        """:meth:`_signal_red` of the pairs with indices ``wanted``."""
        n = len(self._sig_pairs)
        red = np.zeros(n + 1, dtype=bool)
        if self._pair_signal.shape[0] != n:  # pairs are append-only: index arrays follow
            signals = list(dict.fromkeys(t for t, _ in self._sig_pairs))
            number = {t: i for i, t in enumerate(signals)}
            self._pair_signal = np.array([number[t] for t, _ in self._sig_pairs], dtype=np.int64)
            self._pair_link = np.array([k for _, k in self._sig_pairs], dtype=np.int64)
            self._signal_names = signals
        if len(wanted) <= FEW_PAIRS:  # a few: plain Python costs less than array calls
            wanted = wanted.tolist()
            pairs = [self._sig_pairs[u] for u in wanted]
            tls = list(dict.fromkeys(t for t, _ in pairs))  # a signal read once per step
            state_of = dict(zip(tls, self.io.signal_states(tls), strict=True))
            for u, (t, k) in zip(wanted, pairs, strict=True):
                red[u] = state_of[t][k] not in PROCEED_STATES
            return red
        # Each signal read once; its state string's character at the pair's link, found in
        # all the states joined (one array lookup for every pair).
        read, where = np.unique(self._pair_signal[wanted], return_inverse=True)
        names = self._signal_names
        states = self.io.signal_states([names[i] for i in read.tolist()])
        lengths = np.fromiter(map(len, states), np.int64, len(states))
        link = self._pair_link[wanted]
        if not (link < lengths[where]).all():
            raise IndexError("a signal's state has no link of a pair: its program changed?")
        chars = np.frombuffer("".join(states).encode("latin-1"), dtype=np.uint8)
        red[wanted] = ~_PROCEEDS[chars[(np.cumsum(lengths) - lengths)[where] + link]]
        return red

    def movement_authority(self, f_pos, f_v, p_pos) -> np.ndarray:
        """Distance [m] each follower may still run: to the first red signal ahead that its
        convoy's leader has not passed (a red signal behind the leader only protects the route
        the convoy holds, except at a merge where another train competes for the junction), and
        to the rear of the nearest train ahead that is not its predecessor, less d0."""
        other, coupled, gap = self._leaders()
        if self._compiled:
            authority = self._signal_authority_compiled(f_pos, p_pos, coupled)
        else:
            authority = self._signal_authority(f_pos, p_pos, coupled)
        if other.any():
            d0 = self.scenario.controller.d0_m
            authority = np.where(other, np.minimum(authority, gap - d0), authority)
        # (No release point: no follower is in an opening zone.)
        opening = (
            coupled & (f_pos >= self.release_at - OPENING_ZONE_M) if self._any_release else None
        )
        if opening is not None and opening.any():
            # About to be released: open the gap to what SUMO's own following keeps.
            room = gap - SUMO_RAIL_FOLLOW_MARGIN_M - STOP_LINE_M
            authority = np.where(opening, np.minimum(authority, room), authority)
        return authority

    def _signal_authority(self, f_pos, p_pos, coupled) -> np.ndarray:
        """Distance [m] to the first red signal ahead that binds each follower (numpy)."""
        rel = self.sig_coord - f_pos[:, None]
        ahead = (rel > 0.0) & (rel < self._signal_reach[:, None])
        authority = np.full(len(self.followers), np.inf)
        if ahead.any():
            head = self._convoy_head(p_pos)
            # Only a coupled follower (its predecessor is the train right ahead of it, within
            # T2T range) passes reds behind its leader.
            head = np.where(coupled & np.isfinite(head), head, -np.inf)
            passed = self.sig_coord < head[:, None]
            # Signal states are read only when a signal ahead could bind: one the convoy's
            # leader has not passed, or a merge signal.
            candidates = ahead & (~passed | self.sig_merge)
            if candidates.any():
                red = self._signal_red(candidates)
                authority = self._binding_reds(candidates, passed, red, f_pos)
        return authority

    def _binding_reds(self, candidates, passed, red, f_pos) -> np.ndarray:
        red = red[self.sig_pair] & candidates
        contested = red & passed & self.sig_merge
        if contested.any():
            passed = passed & ~self._rivals(contested)
        binding = red & ~passed
        to_signal = np.where(binding, self.sig_coord - STOP_LINE_M, np.inf).min(axis=1)
        return to_signal - f_pos

    def _signal_authority_compiled(self, f_pos, p_pos, coupled) -> np.ndarray:
        """:meth:`_signal_authority` through :mod:`vc_traci.control.kernel`."""
        n = len(f_pos)
        authority = np.full(n, np.inf)
        if not self._sig_pairs:
            return authority
        shape = self.sig_coord.shape
        if self._sig_work is None or self._sig_work[0].shape != shape:
            self._sig_work = (np.empty(shape, dtype=bool), np.empty(shape, dtype=bool))
        cand, passed = self._sig_work
        need = np.zeros(len(self._sig_pairs) + 1, dtype=bool)
        count = kernel.signal_candidates(
            self.sig_coord,
            self.sig_merge,
            self.sig_pair,
            self._signal_reach,
            f_pos,
            p_pos,
            coupled,
            self._chained,
            self._pred_follower,
            self.p_offset,
            self._chain_depth,
            cand,
            passed,
            need,
        )
        if count <= 0:
            return authority
        red = self._signal_red_pairs(np.flatnonzero(need[:-1]))
        contested = kernel.signal_authority(
            self.sig_coord,
            self.sig_pair,
            self.sig_merge,
            cand,
            passed,
            red,
            f_pos,
            STOP_LINE_M,
            authority,
        )
        if contested:  # rivals at a merge: asked of SUMO, as in the numpy path
            return self._binding_reds(cand, passed, red, f_pos)
        return authority

    def _update_paths(self) -> None:
        """Where each predecessor is in its follower's route frame (0 for the same route), and
        where their paths diverge ahead: the follower is released before the signal that
        protects the divergence. A predecessor that is not ahead on its follower's path any
        more releases it at once."""
        api = self.api
        off = np.zeros(len(self.followers))
        release_at = np.full(len(self.followers), np.inf)
        diverge_at = release_at.copy()
        pending, off_path, late = False, [], []
        # One route that passes no edge twice: one frame, offset 0 (``simple``); only the
        # other pairs are looked at.
        for j in np.flatnonzero((self.p_rows >= 0) & ~self._simple).tolist():
            f = self.followers[j]
            p = self.predecessor_of[f]
            fi, pi = self.route_info[f], self.route_info.get(p)
            road = self._road(self.p_rows[j])
            if road.startswith(":"):
                off[j], pending = np.nan, True  # no packet this step; again on the next edge
                continue
            fe, pe = fi["edges"], pi["edges"]
            kf, k, qp, m, q = self._shared_path(f, p, road)
            if k is None:
                # Ahead of it on another path. Where it can no longer stop before the next
                # signal, the follower takes its predecessor's path through (as above).
                f_road = self._road(self.f_rows[j])
                nxt = self._next_signal(j)
                # (Too late means it truly cannot stop before it: a train at rest at a
                # platform, or creeping up to a red, just before a signal is released, not
                # sent the other way.)
                if (
                    nxt is not None
                    and self._cannot_stop_before(j, nxt)
                    and not f_road.startswith(":")
                ):
                    link = api.simulation.findRoute(f_road, road, vType=api.vehicle.getTypeID(f))
                    if link.edges:
                        late.append((f, list(link.edges) + list(pe[qp + 1 :])))
                        continue
                off_path.append(f)
                continue
            off[j] = fi["index_start"][k] - pi["index_start"][qp]
            if m < len(fe) and q < len(pe):  # both go on, on different edges
                diverge_at[j] = fi["index_start"][m]
                before = [x for x, _, _ in fi["signals"] if x <= fi["index_start"][m] + 1e-6]
                release_at[j] = before[-1] if before else fi["index_start"][m]
                if self._cannot_stop_before(j, release_at[j]):
                    # Too late to part safely (a route changed near the junction): the convoy
                    # holds one route through it, so the follower takes its predecessor's.
                    late.append((f, list(fe[kf:k]) + list(pe[qp:])))
        self.p_offset, self.release_at, self.diverge_at = off, release_at, diverge_at
        self._any_release = bool(np.isfinite(release_at).any())
        self._any_diverge = bool(np.isfinite(diverge_at).any())
        self._offset_any = bool(np.any(off != 0.0))
        self._cross = ~self._same_route & np.isfinite(off) & (self.p_rows >= 0)
        self._any_cross = bool(self._cross.any())
        self._offsets_dirty = pending
        taken = []
        for f, edges in late:
            self._route_watch.add(f)  # its next read takes the new route's id
            try:
                api.vehicle.setRoute(f, edges)
            except api.TraCIException as err:
                _log.warning("%s could not take its predecessor's route: %s", f, err)
                continue
            i = self.row_of[f]
            self.coupling_events.append(
                (
                    self.time_s,
                    "route_taken",
                    f,
                    self.predecessor_of[f],
                    self._road(i),
                    float(self.position[i]),
                    "too late to part: takes its predecessor's route",
                )
            )
            taken.append(f)
        if taken:
            self._on_rerouted(taken)  # its new route at once (rebuilds; paths looked at again)
        for f in off_path:
            self._release(f, "predecessor off its path")

    def _couple_trains(self) -> None:
        """Dynamic coupling: a SUMO-driven train couples to the train ahead of it when that
        train is within T2T range on its path, their paths coincide for ``min_common_m``
        ahead (or to where one of them leaves), they serve the same stations on that stretch,
        and the RBD (5) already holds with a margin, so that handing it from SUMO's authority
        to the RBD barrier changes nothing at once. Logged in ``coupling_events``."""
        api, cp = self.api, self.scenario.coupling
        d0 = self.scenario.controller.d0_m
        coupled = False
        # A convoy is a chain: a train has at most one follower. (Two followers of one train
        # would each count the other outside their convoy only if SUMO reports it as a rival
        # at the merge, which it does not for trains it does not drive.)
        taken = set(self.predecessor_of.values())
        for x in list(self.ids):
            if x in self.handed_over or x in self.predecessor_of:
                continue
            i = self.row_of[x]
            if not np.isfinite(self.position[i]) or api.vehicle.isStopped(x):
                continue
            lead = api.vehicle.getLeader(x, cp.range_m)
            if not lead or lead[0] not in self.row_of or lead[0] in taken:
                continue
            if x in self._convoy_of_follower(lead[0]):
                continue
            y = lead[0]
            j = self.row_of[y]
            fx, fy = self.train_of[x], self.train_of[y]
            common, same_stops, y_front = self._common_path(x, y)
            if not np.isfinite(y_front):
                continue
            # The gap (4) the barrier will see once coupled: y's front in x's route frame less
            # its length. Not SUMO's leader gap: at a merge SUMO reports a train still
            # crossing from the other branch with the gap to the junction, while its rear
            # in x's frame (on the branch, behind the merge point) is much closer.
            gap = y_front - fy.length_m - float(self.position[i])
            safe = float(
                spacing.safe_gap(
                    self.speed[i], self.speed[j], fx.service_brake, fy.emergency_brake, d0
                )
            )
            if gap < safe + COUPLING_MARGIN_M:
                continue
            # Hysteresis: never couple where it would be released again at once.
            reach = release_distance_m(float(self.speed[i]), fx.service_brake, self.dt_s)
            need = max(cp.min_common_m, reach + 100.0)
            if common < need or not same_stops:
                continue
            self.predecessor_of[x] = y
            taken.add(y)
            self._own_dwell.add(x)
            self._hand_over(x, float(self.position[i]))
            edge = self._road(i)
            self.coupling_events.append(
                (self.time_s, "coupling", x, y, edge, float(self.position[i]), "paths coincide")
            )
            coupled = True
        if coupled:
            self._rebuild_arrays()

    def _shared_path(self, f: str, p: str, road: str):
        """Where ``p`` (on edge ``road``) is on ``f``'s route, and how far their routes run
        together: ``(kf, k, qp, m, q)``: f's route index, the index of ``road`` on f's route
        at or after it (None: not ahead on f's path), p's route index, and the first indices
        where the two routes differ (m on f's, q on p's; past the end where one ends)."""
        api = self.api
        fe, pe = self.route_info[f]["edges"], self.route_info[p]["edges"]
        kf, qp = api.vehicle.getRouteIndex(f), api.vehicle.getRouteIndex(p)
        k = next((k for k in range(kf, len(fe)) if fe[k] == road), None)
        if k is None:
            return kf, None, qp, None, None
        m, q = k, qp
        while m < len(fe) and q < len(pe) and fe[m] == pe[q]:
            m, q = m + 1, q + 1
        return kf, k, qp, m, q

    def _common_path(self, x: str, y: str) -> tuple[float, bool, float]:
        """How far [m] ahead of ``y`` the routes of ``x`` and ``y`` coincide (inf when one of
        them ends on the common stretch), whether both stop at the same stations there, and
        y's front in x's route frame [m] (-inf, -inf, False when y is not ahead on x's path)."""
        api = self.api
        road = self._road(self.row_of[y])
        if road.startswith(":"):
            return -np.inf, False, -np.inf
        xi, yi = self.route_info[x], self.route_info[y]
        _, k, qy, m, q = self._shared_path(x, y, road)
        if k is None:
            return -np.inf, False, -np.inf
        end = xi["index_start"][m] if m < len(xi["edges"]) and q < len(yi["edges"]) else np.inf
        y_pos = xi["index_start"][k] + self._lane_pos(self.row_of[y])
        x_pos = float(self.position[self.row_of[x]])
        stretch = (x_pos, end)

        def stops(vid, info, frame_shift):
            on = {
                sid for sid, a, b in info["stations"] if stretch[0] < b + frame_shift < stretch[1]
            }
            return {st.stoppingPlaceID for st in api.vehicle.getStops(vid)} & on

        # y's stations in x's frame: shift by the offset of the common edge.
        shift = xi["index_start"][k] - yi["index_start"][qy]
        if y in self.handed_over:
            y_stops = {sid for sid, _ in self.stop_ids.get(y, [])}
            y_stops &= {sid for sid, a, b in yi["stations"] if stretch[0] < b + shift < stretch[1]}
        else:
            y_stops = stops(y, yi, shift)
        return end - y_pos, stops(x, xi, 0.0) == y_stops, y_pos

    def _refresh_offsets(self) -> None:
        """Followers on another route than their predecessor: the predecessor's position in
        the follower's frame from SUMO's own gap when both are on one lane (the routes' frames
        differ by the junction lanes each took; the gap is SUMO's geometry, exactly)."""
        for j in np.flatnonzero(self._cross).tolist():
            f = self.followers[j]
            lead = self._leader_map().get(f)
            # Only on one lane: across a junction SUMO may report a train approaching on a
            # conflicting link as the leader, with the gap to the junction.
            same_lane = self._road(self.f_rows[j]) == self._road(self.p_rows[j])
            if same_lane and lead and lead[0] == self.predecessor_of.get(f):
                front = self.position[self.f_rows[j]] + lead[1] + self.min_gap[f]
                pred_front = front + self.pred_length_m[j]
                self.p_offset[j] = pred_front - self.position[self.p_rows[j]]
        self._offset_any = True

    def _cannot_stop_before(self, j: int, point_m: float) -> bool:
        """Would follower j, braking at SB from the next step on, run past ``point_m``?"""
        x, v = float(self.position[self.f_rows[j]]), float(self.speed[self.f_rows[j]])
        b = float(self.follower_params.service_brake[j])
        return x + v * self.dt_s + v * v / (2.0 * b) > point_m

    def _release_diverging(self) -> None:
        """Release every follower that could no longer stop at SB before the signal that
        protects its divergence from its predecessor's path (plus a margin): from there SUMO
        drives it, and that signal keeps it apart from its former predecessor."""
        f_pos, f_v = self.position[self.f_rows], self.speed[self.f_rows]
        reach = f_pos + release_distance_m(f_v, self.follower_params.service_brake, self.dt_s)
        for j in np.flatnonzero(reach >= self.release_at).tolist():
            self._release(self.followers[j], "paths diverge ahead")

    def _release_lagging(self) -> None:
        """Release (one per call) a follower whose predecessor is already wholly past the
        point where their paths part, when it can still stop at SB before its next signal: it
        lagged behind (a red held it) and need not wait until its release point. One that
        could not stop stays coupled until then, as planned."""
        # Only predecessors on the network have a divergence point (``_update_paths``).
        rows = np.where(self.p_rows >= 0, self.p_rows, 0)
        rear = self.position[rows] + self.p_offset - self.pred_length_m
        # Its rear past the point: no part of it is on the follower's path any more.
        for j in np.flatnonzero(rear > self.diverge_at).tolist():
            nxt = self._next_signal(j)
            if nxt is None or not self._cannot_stop_before(j, nxt):
                self._release(self.followers[j], "predecessor past the divergence")
                return

    def _next_signal(self, j: int) -> float | None:
        """Coordinate of the next rail signal ahead of follower j on its route [m], or None."""
        x = self.position[self.f_rows[j]]
        return next((s for s, _, _ in self.route_info[self.followers[j]]["signals"] if s > x), None)

    def _release(self, f: str, reason: str) -> None:
        """Hand a follower back to SUMO (decoupling): SUMO's speed mode, its remaining stops
        that it can still brake for, no predecessor; logged in ``coupling_events``."""
        api, i = self.api, self.row_of[f]
        pos, v = float(self.position[i]), float(self.speed[i])
        api.vehicle.setSpeed(f, -1.0)
        api.vehicle.setSpeedMode(f, SPEED_MODE_SUMO)
        reach = pos + v * v / (2.0 * self.train_of[f].service_brake) + STOP_LINE_M
        points = self._stop_points(f)
        remaining = list(self.stop_ids.get(f, []))
        dwelling = self._dwelling(f)
        if dwelling is not None:  # the rest of its dwell, at the platform it stands at
            k, left_s = dwelling
            remaining = remaining[k:]
            remaining[0] = (remaining[0][0], left_s)
            points[remaining[0][0]] = np.inf
        for sid, duration in remaining:
            if points.get(sid, -np.inf) > reach:
                try:
                    api.vehicle.setBusStop(f, sid, duration=duration)
                except api.TraCIException as err:
                    _log.warning("released %s: stop %s not restored: %s", f, sid, err)
        edge = self._road(i)
        self._drop_follower(f)
        pred = self.predecessor_of.pop(f, None)
        self.coupling_events.append((self.time_s, "decoupling", f, pred, edge, pos, reason))
        self.handed_over.discard(f)
        self._own_dwell.discard(f)
        self._stop_state.pop(f, None)
        self._rebuild_arrays()

    def _leaders(self):
        """SUMO's leader of each follower on its path within the look-ahead, as masks (another
        train / its predecessor) and the gap to it [m, front to rear, minGap included]."""
        none = ("", 0.0)
        n = len(self.followers)
        if self._leads_followers is self.followers:
            leads = self._leads[:n]
            if self.io.subscribes:  # None without a leader (the getters give ("", -1))
                leads = [lead or none for lead in leads]
        else:
            of = self._leader_map()
            leads = [of.get(f) or none for f in self.followers]
        names, gaps = zip(*leads, strict=True) if n else ((), ())
        gap = np.fromiter(gaps, float, n) + self._f_min_gap
        coupled = np.fromiter(map(operator.eq, names, self._pred_id_list), bool, n)
        other = np.fromiter(map(bool, names), bool, n) & ~coupled
        return other, coupled, gap

    def _leader_map(self) -> dict:
        """Follower -> SUMO's leader (id, gap [m]) as read this step (None: no leader)."""
        if self._leader_of is None:
            self._leader_of = dict(zip(self._leads_ids, self._leads, strict=True))
        return self._leader_of

    def _convoy_head(self, p_pos: np.ndarray) -> np.ndarray:
        """Front of each follower's convoy leader [m, in the follower's route frame]: its
        predecessor's position, or, where the predecessor is a follower too, that follower's
        head carried over by the frame offset (a fixed point, at most one pass per train)."""
        head = p_pos
        if self._chain_depth:
            idx = np.where(self._chained, self._pred_follower, 0)
            for _ in range(self._chain_depth):
                head = np.where(self._chained, head[idx] + self.p_offset, p_pos)
        return head

    def _rivals(self, contested: np.ndarray) -> np.ndarray:
        """For red merge signals a follower would pass behind its predecessor: True where a
        train outside the convoy competes for the junction (SUMO's rival vehicles)."""
        out = np.zeros_like(contested)
        tl = self.api.trafficlight
        for j, k in zip(*np.nonzero(contested), strict=True):
            t, link = self._sig_pairs[self.sig_pair[j, k]]
            convoy = self._convoy_of_follower(self.followers[j])
            rivals = set(tl.getRivalVehicles(t, link)) | set(tl.getPriorityVehicles(t, link))
            out[j, k] = bool(rivals - convoy)
        return out

    def _convoy_of_follower(self, f: str) -> set[str]:
        members, v = {f}, f
        while v in self.predecessor_of:
            v = self.predecessor_of[v]
            members.add(v)
        return members

    def _check_entry(self, vid: str) -> None:
        """A follower must enter the network behind its predecessor with the RBD (5) holding:
        the controller keeps a safe state safe, it cannot make an unsafe entry safe."""
        pred = self.predecessor_of[vid]
        if pred not in self.base_m or pred in self.gone:
            return  # not on the network (yet, or any more): nothing to be ahead of
        api = self.api
        follower, predecessor = self.train_of[vid], self._train_of_id(pred)
        v, v_p = api.vehicle.getSpeed(vid), api.vehicle.getSpeed(pred)
        gap = float(
            spacing.gap(
                self.base_m[pred] + api.vehicle.getDistance(pred),
                self.base_m[vid],
                predecessor.length_m,
            )
        )
        safe = float(
            spacing.safe_gap(
                v,
                v_p,
                follower.service_brake,
                predecessor.emergency_brake,
                self.scenario.controller.d0_m,
            )
        )
        if gap < safe - ENTRY_TOLERANCE_M:
            raise ConfigError(
                f"vehicle[{vid!r}]",
                f"follower enters the network {gap:.2f} m behind its predecessor {pred!r} at "
                f"{v:.2f} m/s, below the safe gap {safe:.2f} m (5): depart it further back, "
                'at rest (departSpeed="0"), or later',
                self.scenario.vehicles[vid].source if vid in self.scenario.vehicles else None,
            )

    def _train_of_id(self, vid: str) -> train.TrainParams:
        """Physics of a vehicle, also before it departed (from the route files' vType)."""
        if vid in self.train_of:
            return self.train_of[vid]
        return self.scenario.train_for(self.scenario.vehicles[vid].vtype)

    def _drop_follower(self, f: str) -> None:
        """``f`` is no follower any more (released, or it left): its row goes."""
        self._dropped.add(f)
        pred = self.predecessor_of.get(f)
        if self.follower_of.get(pred) == f:
            del self.follower_of[pred]

    def _dwelling(self, f: str) -> tuple[int, float] | None:
        """(index into its stops, dwell left [s]) of a follower dwelling under the
        controller's stop plan now, else None."""
        if self.stops is None or f not in self._stop_followers:
            return None
        j = self._stop_followers.index(f)
        until = float(self.stops.dwell_until[j])
        if not np.isfinite(until) or int(self.stops.next[j]) >= len(self.stop_ids.get(f, [])):
            return None
        return int(self.stops.next[j]), max(until - self.time_s, 0.0)

    def _rebuild_stops(self) -> None:
        if self.stops is not None:
            for j, f in enumerate(self._stop_followers):
                if f in self.handed_over:  # a released train's plan is SUMO's again
                    self._stop_state[f] = (
                        int(self.stops.next[j]),
                        float(self.stops.dwell_until[j]),
                    )
        sequential = self.scenario.station_policy == "sequential"
        plans = [
            self.stop_plan[f] if sequential or f in self._own_dwell else [] for f in self.followers
        ]
        points, dwell, start = padded(plans, (np.inf, 0.0, np.inf))
        state = [self._stop_state.get(f, (0, np.nan)) for f in self.followers]
        # Sharing a platform: at rest with at least half the train on it (SUMO's rule).
        half = 0.5 * self.follower_params.length_m[:, None]
        self.stops = StationStops(
            points,
            dwell,
            self.follower_params.service_brake,
            [s[0] for s in state],
            [s[1] for s in state],
            arrive_from_m=None if sequential else np.minimum(start + half, points) - 1e-9,
        )
        self._stop_followers = list(self.followers)

    def _update_membership(self) -> None:
        sim = self.api.simulation
        arrived = set(sim.getArrivedIDList())
        departed = sim.getDepartedIDList()
        if not arrived and not departed:
            return
        t0 = time.perf_counter()
        keep = None
        if arrived:
            rows = sorted(r for r in (self.row_of.get(v) for v in arrived) if r is not None)
            for vid in arrived:
                f = self.follower_of.get(vid)
                row = self.row_of.get(vid)
                if f is None or self.predecessor_of.get(f) != vid:
                    continue
                if row is not None and row < len(self.position):
                    state = (self.position[row], self.speed[row], self.time_s - self.dt_s)
                    self.gone[vid] = tuple(float(x) for x in state)
                self._dirty.add(f)
                # A follower runs out behind a predecessor that left where its own route ends;
                # one whose route goes on (another lap, another exit) is released: SUMO drives
                # it from here.
                if f in arrived or row is None or f not in self._follower_set:
                    continue
                j = self.followers.index(f)
                left_at = self.position[row] + self.p_offset[j]  # in the follower's frame
                if self.route_info[f]["end"] - left_at > LEFT_ELSEWHERE_M:
                    self._to_release.add(f)
            keep = np.ones(len(self.ids), dtype=bool)
            keep[rows] = False
            for r in reversed(rows):
                del self.ids[r]
                del self._route_ids[r]
            self._seq, self.base = self._seq[keep], self.base[keep]
            self._route_index = self._route_index[keep]
            for f in arrived & self.handed_over:
                self._drop_follower(f)
            self.handed_over -= arrived
            self._leader_watch -= arrived
        n_before = len(self.ids)
        for vid in departed:
            self._on_departed(vid)
        new = self.ids[n_before:]
        if new:
            self._seq = np.concatenate(
                [self._seq, np.fromiter((self._seq_of[v] for v in new), np.int64, len(new))]
            )
            self.base = np.concatenate(
                [self.base, np.fromiter((self.base_m[v] for v in new), float, len(new))]
            )
            self._route_ids += [self.route_id_of[v] for v in new]
            self._route_index = np.concatenate(
                [self._route_index, [float(self.route_index_of[v]) for v in new]]
            )
        self.rows_version += 1
        self.rows_change = (keep, len(new))
        # Last step's speeds in the new rows (NaN for the vehicles that came, and for all if
        # the last read does not match the rows it had): accel_of.
        kept = len(self.ids) - len(new)
        if keep is None and len(self.speed) == kept:
            last = self.speed
        elif keep is not None and len(self.speed) == len(keep):
            last = self.speed[keep]
        else:
            last = np.full(kept, np.nan)
        self._speed_before = np.concatenate([last, np.full(len(new), np.nan)])
        self._rebuild_arrays()
        self.membership_events += 1
        self.membership_wall_s += time.perf_counter() - t0

    # --- the step -------------------------------------------------------------------------
    def read_state(self) -> None:
        """Positions along the route and speeds of every tracked vehicle, their routes, and
        SUMO's leader of every vehicle whose leader is watched (followers)."""
        every = self.routes_can_change or self._reads % ROUTE_CHECK_STEPS == 0
        self._reads += 1
        if every:
            speed, distance, route_ids, index = self.io.read(self.ids)
        else:
            rows, watched = self._watched_routes()
            speed, distance, some_ids, some_index = self.io.read(self.ids, watched)
            route_ids, index = self._route_ids.copy(), self._route_index.copy()
            for r, rid in zip(rows.tolist(), some_ids, strict=True):
                route_ids[r] = rid
            index[rows] = some_index
        # A vehicle in transit (teleporting) reports SUMO's invalid value for all of these:
        # it becomes NaN here, so it never reaches the math or an output as a number.
        if len(speed) == len(self._route_index) and rk.AVAILABLE:
            flags = rk.read_checks(speed, distance, index, self._route_index, INVALID)
        else:
            flags = int(bool(len(speed)) and min(speed.min(), distance.min()) <= INVALID)
            flags |= 2 * bool((index < self._route_index).any())
        self._any_invalid = bool(flags & 1)
        if self._any_invalid:
            invalid = (speed == INVALID) | (distance == INVALID)
            speed[invalid] = distance[invalid] = np.nan
            self._invalid = invalid
        before = self._speed_before if self._speed_before is not None else self.speed
        step_ago = abs(self.time_s - self._read_at_s - self.dt_s) < 1e-9
        self._speed_prev = before if step_ago and len(before) == len(speed) else None
        self._speed_before, self._read_at_s = None, self.time_s
        self.speed, self.position = speed, self.base + distance
        # A follower released or coupled later in the step is looked up by name (_leaders).
        ids = self._leader_ids
        self._leads = self.io.leaders(ids, self._leader_rows, LEADER_LOOKAHEAD_M) if ids else []
        self._leads_ids, self._leads_followers, self._leader_of = ids, self.followers, None
        # Route changes: a new route id, or a drop of the route index (a rerouter may assign a
        # named route again). Compared in bulk against the last step (rows of vehicles that
        # came since hold their values at departure); per vehicle only when something changed.
        changed = []
        if flags & 2 or route_ids != self._route_ids:
            drop = index < self._route_index
            changed = [
                v
                for v, rid, d in zip(self.ids, route_ids, drop.tolist(), strict=True)
                if d or rid != self.route_id_of[v]
            ]
        self._route_ids, self._route_index = route_ids, index
        if changed and not self.routes_can_change:
            unexpected = [v for v in changed if v not in self._route_watch]
            self.unexpected_route_changes += len(unexpected)
            self._route_watch.update(unexpected)
        if changed:
            # SUMO drops a vehicle's speed command when its route is replaced (a rerouter, a
            # setRoute): send it again before the next move.
            self._resend.update(changed)
            self._on_rerouted(changed)

    def _road(self, row: int) -> str:
        """The edge (or junction lane, ``:...``) the vehicle of ``row`` is on."""
        return self.io.road(row, self.ids[row])

    def _lane_pos(self, row: int) -> float:
        return self.io.lane_pos(row, self.ids[row])

    def accel_of(self, rows: np.ndarray) -> np.ndarray:
        """SUMO's acceleration of the vehicles of ``rows`` [m/s^2] (NaN in transit)."""
        rows = np.asarray(rows, dtype=int)
        if self.io.subscribes or self._speed_prev is None or len(rows) <= FEW_ROWS:
            accel = self.io.accel(self._ids_of_rows(rows), rows)
        else:
            # SUMO's acceleration is (v - v_before) / dt of the step, bit for bit (its
            # SPEED2ACCEL; checked on 650,000 vehicle-steps of 5 scenarios): computed from the
            # speeds read, asked of SUMO only where last step's speed is unknown (a vehicle
            # that just came, or comes back from transit).
            accel = (self.speed[rows] - self._speed_prev[rows]) / self.dt_s
            unknown = np.flatnonzero(accel != accel)
            if len(unknown):
                sub = rows[unknown]
                accel[unknown] = self.io.accel([self.ids[r] for r in sub.tolist()], sub)
        if self._any_invalid:  # (SUMO reports its invalid value only for a vehicle in transit)
            bad = (accel == INVALID) | self._invalid[rows]
            accel[bad] = np.nan
        return accel

    def _ids_of_rows(self, rows: np.ndarray) -> list[str]:
        return self._pred_list if rows is self.p_rows else [self.ids[r] for r in rows.tolist()]

    @property
    def accel(self) -> np.ndarray:
        """Acceleration of every tracked vehicle [m/s^2] (read when asked)."""
        return self.accel_of(np.arange(len(self.ids)))

    def _on_rerouted(self, vids: list[str]) -> None:
        """New routes (rerouters, changeTarget, setRoute from the user's loop): the vehicle's
        route data follow the new route, in coordinates continuous where it is now (speed
        limits, stations, signals and the path to its predecessor all follow)."""
        api, done = self.api, False
        for v in vids:
            i = self.row_of[v]
            if self._road(i).startswith(":") or not np.isfinite(self.position[i]):
                self._route_index[i] = 1 << 30  # seen again next step
                self._route_ids[i] = ""
                self._route_watch.add(v)
                continue  # inside a junction: take the new route when on an edge again
            new = self.geometry.route(tuple(api.vehicle.getRoute(v)))
            index = api.vehicle.getRouteIndex(v)
            delta = float(self.position[i] - (new["index_start"][index] + self._lane_pos(i)))
            self.route_info[v] = shifted(new, delta)
            self.route_id_of[v] = self._route_ids[i]
            self.rerouted.append(v)
            for f in (v, self.follower_of.get(v)):
                if f is not None:
                    self._dirty.add(f)
            if v in self.stop_ids:  # its remaining stops, on the new route
                points = self._stop_points(v)
                ahead = [
                    (sid, d)
                    for sid, d in self.stop_ids[v]
                    if points.get(sid, -1) > self.position[i]
                ]
                if v in self.handed_over:
                    ahead = self._take_sumo_stops(v, ahead, points, float(self.position[i]))
                self.stop_ids[v] = ahead
                self.stop_plan[v] = self._plan(v, ahead)
                self._stop_state.pop(v, None)
            done = True
        if done:
            self.route_version += 1
            self._rebuild_arrays()

    def _remove_sumo_stops(self, vid: str) -> None:
        """SUMO's stops override setSpeed: a follower's stops are the controller's."""
        while self.api.vehicle.getStops(vid):
            self.api.vehicle.replaceStop(vid, 0, "")

    def _take_sumo_stops(self, v: str, ahead: list, points: dict, position_m: float) -> list:
        """A follower's new route (a rerouter's named route) brings SUMO stops along. SUMO's
        stops override setSpeed, so, as at the hand-over, the controller's plan takes them
        over (in route order) and SUMO's are removed."""
        api = self.api
        sumo_stops = api.vehicle.getStops(v)
        if not sumo_stops:
            return ahead
        have = {sid for sid, _ in ahead}
        extra = [
            (st.stoppingPlaceID, st.duration)
            for st in sumo_stops
            if st.stoppingPlaceID in points
            and st.stoppingPlaceID not in have
            and points[st.stoppingPlaceID] > position_m
        ]
        self._remove_sumo_stops(v)
        return sorted(ahead + extra, key=lambda stop: points[stop[0]])

    def _watched_routes(self) -> tuple[np.ndarray, list[str]]:
        """Rows and ids of the vehicles of ``_route_watch`` on the network, in row order."""
        key = (self.rows_version, len(self._route_watch))  # the watch only grows
        if key != self._route_rows_key:
            rows = sorted(r for r in map(self.row_of.get, self._route_watch) if r is not None)
            self._route_rows = np.array(rows, dtype=np.int64)
            self._route_watch_ids = [self.ids[r] for r in rows]
            self._route_rows_key = key
        return self._route_rows, self._route_watch_ids

    def predecessor_state(self):
        """(position, speed, accel) each follower's predecessor sends. One that has left the
        network is a virtual train running on at its last speed (see ``_rebuild_arrays``); one
        that has not departed yet, or is in transit, sends nothing (NaN: a lost packet)."""
        real = self.p_rows >= 0
        if self._all_real:
            r = self.p_rows
            pos = self.position[r] + self.p_offset if self._offset_any else self.position[r]
            return pos, self.speed[r], self.accel_of(r), real
        rows = np.where(real, self.p_rows, 0)
        nan = np.full(len(rows), np.nan)
        if len(self.ids):
            pos = np.where(real, self.position[rows] + self.p_offset, nan)
            v = np.where(real, self.speed[rows], nan)
            a = np.where(real, self.accel_of(rows), nan)
        else:
            pos, v, a = nan, nan.copy(), nan.copy()
        left = self.has_left & ~real
        if left.any():
            p0, v0, t0 = self.gone_state[:, left]
            pos[left] = np.maximum(p0 + v0 * (self.time_s - t0), self.virtual_front[left])
            v[left], a[left] = v0, 0.0
        return pos, v, a, real

    def step(self, t=0) -> bool:
        self.time_s = self.api.simulation.getTime()
        self._update_membership()
        self.read_state()
        if self._dynamic and self.time_s + 1e-9 >= self._next_coupling_check:
            self._next_coupling_check = self.time_s + self.scenario.coupling.check_every_s
            self._couple_trains()
        if not (self.control and self.followers):
            self.last_output = None
            self._resend.clear()
            return True
        if self._to_release:
            for f in sorted(self._to_release & self.handed_over):
                self._release(f, "predecessor left the network elsewhere")
            self._to_release.clear()
        # Paths before control: a release rebuilds the arrays, so look again (each pass
        # releases at least one follower or ends).
        for _ in range(len(self.followers) + 1):
            if self._offsets_dirty:
                self._update_paths()
            before = len(self.followers)
            if self._any_release:
                self._release_diverging()
            if len(self.followers) == before and self._any_diverge:
                self._release_lagging()  # after the planned releases: they come first
            if len(self.followers) == before and not self._offsets_dirty:
                break
        if not self.followers:
            self.last_output = None
            return True
        if self._any_cross:
            self._refresh_offsets()
        p_pos, p_v, p_a, _ = self.predecessor_state()
        f_pos, f_v = self.position[self.f_rows], self.speed[self.f_rows]
        # Movement authority: brake at SB to stop before its end (a speed limit of 0 there).
        authority = self.movement_authority(f_pos, f_v, p_pos)
        limit = self._speed_limit(f_pos, f_v, authority)
        res = self.follower_step.step(
            self.time_s,
            f_pos,
            f_v,
            p_pos,
            p_v,
            p_a,
            speed_limit_mps=limit,
            accel_cap_mps2=None
            if self.stops is None
            else self.stops.update(self.time_s, f_pos, f_v),
        )
        v_new = res.speed_next_mps
        self.follower_steps += len(self.followers)
        # setSpeed holds until changed (speed mode 0 applies it exactly every step), so only a
        # changed command is sent. NaN: a follower without a valid state keeps its command.
        if self._resend_every_step:  # the reference behaviour
            changed = np.flatnonzero(v_new == v_new)
        else:
            changed = v_new != self._sent_mps
            if self._resend:
                changed |= np.fromiter((f in self._resend for f in self.followers), bool)
                self._resend.clear()
            changed = np.flatnonzero(changed)
        if len(changed):
            speeds = v_new[changed]
            valid = speeds == speeds
            if not valid.all():
                changed, speeds = changed[valid], speeds[valid]
            set_speed, fol = self.io.set_speed, self.followers
            for j, speed in zip(changed.tolist(), speeds.tolist(), strict=True):
                set_speed(fol[j], speed)
            self._sent_mps[changed] = speeds
        self.last_command_mps = v_new
        self.last_output, self.last_rx = res.out, res.rx
        return True

    def _speed_limit(self, f_pos, f_v, authority) -> np.ndarray:
        """The speed limit of the step [m/s]: the track's, with the braking curve to every
        lower limit ahead (at SPEED_CURVE_FRACTION of SB, from where the train is after this
        step), the vType's, and the braking curve to the end of the movement authority. Also
        keeps the track limit in force at each follower (``_track_limit``, for overspeed)."""
        b = self._curve_decel
        if self._compiled:
            prof = self.speed_profile
            limit, self._track_limit = np.empty(len(f_pos)), np.empty(len(f_pos))
            kernel.speed_limits(
                f_pos,
                f_v,
                prof.starts_m,
                prof._ends,
                prof._limits_sq,
                prof.limits_mps,
                b,
                self.follower_max_speed,
                authority,
                self.dt_s,
                limit,
                self._track_limit,
            )
            return limit
        self._track_limit = None
        track = self.speed_profile.allowed_speed(f_pos, b, f_v * self.dt_s)
        limit = np.minimum(track, self.follower_max_speed)
        if np.isfinite(authority).any():
            room = np.maximum(authority - f_v * self.dt_s, 0.0)
            limit = np.minimum(limit, np.sqrt(2.0 * b * room))
        return limit

    # --- measurements ---------------------------------------------------------------------
    def overspeed_mps(self) -> np.ndarray:
        """Speed above the track's limit at its position [m/s] of every controlled follower."""
        if not self.followers:
            return np.zeros(0)
        f = self.f_rows
        if self._track_limit is not None and len(self._track_limit) == len(f):
            return self.speed[f] - self._track_limit  # computed by the step, at these positions
        return self.speed[f] - self.speed_profile.limit_at(self.position[f])

    def rbd_margins(self) -> np.ndarray:
        """True gap - safe gap (5) [m] of every follower whose predecessor is on the network."""
        if not self.followers:
            return np.zeros(0)
        out, rx = self.last_output, self.last_rx
        if self._all_real and out is not None and not rx.stale.any():
            # Fresh packets are this step's true states: the controller's deviation is the margin.
            return out.deviation_m
        _, gap, safe = self.true_spacing()
        return gap - safe

    def true_spacing(self):
        """(follower indices with a real predecessor, true gap (4), safe gap (5)) [m]."""
        real = self.p_rows >= 0
        if real.any():
            state_ok = np.isfinite(self.position) & np.isfinite(self.speed)
            rows = np.where(real, self.p_rows, 0)
            real &= state_ok[rows] & state_ok[self.f_rows]
        real = np.flatnonzero(real)
        f, p = self.f_rows[real], self.p_rows[real]
        p_pos = self.position[p] + self.p_offset[real]
        gap = spacing.gap(p_pos, self.position[f], self.pred_length_m[real])
        safe = spacing.safe_gap(
            self.speed[f],
            self.speed[p],
            self.follower_params.service_brake[real],
            self.pred_emergency_brake[real],
            self.scenario.controller.d0_m,
        )
        return real, gap, safe
