"""VirtualCouplingListener: hands convoy followers to the HOCBF controller inside SUMO.

Usable in any libsumo/TraCI script, as SUMO's platooning plugin simpla is::

    import libsumo as traci                     # or: import traci
    from vc_traci.config import load_scenario
    from vc_traci.sumo.plugin import VirtualCouplingListener

    traci.start(["sumo", "-c", "metro.sumocfg"])
    vc = VirtualCouplingListener(traci, load_scenario("sumo_scenarios/metro_line"))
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

import numpy as np
from traci.step import StepListener

from ..config import Scenario
from ..control import spacing, train
from ..control.channel import DelayEpisode, DelayEpisodes, T2TChannel
from ..control.controller import ControlOutput, FollowerController
from ..control.follower_step import FollowerStep
from ..control.speed_limits import SpeedProfile
from ..control.stopping import StationStops
from ..errors import ConfigError
from .routes import RouteGeometry, padded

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
# SUMO options that would let SUMO teleport a waiting train (a positive value enables them).
TELEPORT_OPTIONS = (
    "time-to-teleport",
    "time-to-teleport.highways",
    "time-to-teleport.bidi",
    "time-to-teleport.railsignal-deadlock",
)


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


class VirtualCouplingListener(StepListener):
    """A TraCI step listener running every VC follower of ``scenario`` in one batch.

    With ``control=False`` it only tracks vehicles (the ``--no-vc`` baseline uses the same
    reads, so timings compare like with like). ``delay_model`` replaces the scenario's delay
    episodes by any model of :mod:`vc_traci.control.channel` (links: followers in handover order).
    With ``control=True`` SUMO must run without teleports (``--time-to-teleport -1``).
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
    ):
        super().__init__()
        self.api = api
        self.scenario = scenario
        self.control = control
        self.dt_s = api.simulation.getDeltaT()
        self.geometry = RouteGeometry(api)
        self._c = api.constants if hasattr(api, "constants") else __import__("traci").constants
        self._vars = [
            self._c.VAR_SPEED,
            self._c.VAR_DISTANCE,
            self._c.VAR_ACCELERATION,
            self._c.VAR_ROAD_ID,
            self._c.VAR_LANEPOSITION,
        ]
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
        self.train_of: dict[str, train.TrainParams] = {}  # by vehicle, from its vType (kept)
        self.route_info: dict[str, dict] = {}
        # Followers under control, in link order.
        self.followers: list[str] = []
        self.handed_over: set[str] = set()
        # Sequential station policy: each follower's own stops (stop point [m], dwell [s]).
        self.stop_plan: dict[str, list[tuple[float, float]]] = {}
        self.stops: StationStops | None = None
        self._stop_state: dict[str, tuple[int, float]] = {}
        episodes = [DelayEpisode(0, d.start_s, d.tau_s, d.end_s) for d in scenario.delays]
        self._delay_model = delay_model
        channel = T2TChannel(
            0, self.dt_s, delay_model if delay_model is not None else DelayEpisodes(episodes)
        )
        controller = FollowerController(scenario.controller, train.TrainArrays.stack([]), [], [])
        self.follower_step = FollowerStep(controller, channel)
        self.channel, self.controller = channel, controller
        self.membership_version = 0
        self.last_output: ControlOutput | None = None
        self.last_rx = None
        self.last_command_mps = np.zeros(0)
        self.time_s = 0.0
        self.position = self.speed = self.accel = np.zeros(0)
        self._rebuild_arrays()

    # --- membership -----------------------------------------------------------------------
    def _on_departed(self, vid: str) -> None:
        api = self.api
        api.vehicle.subscribe(vid, self._vars)
        self.ids.append(vid)
        self.route_info[vid] = self.geometry.route(tuple(api.vehicle.getRoute(vid)))
        # Route coordinate at departure (the odometer starts at 0 there): the start of the
        # departure edge along the route (departEdge may be a later one) + the lane position.
        index = api.vehicle.getRouteIndex(vid)
        starts = self.route_info[vid]["index_start"]
        edge_start = starts[index] if 0 <= index < len(starts) else 0.0
        self.base_m[vid] = edge_start + api.vehicle.getLanePosition(vid)
        self.max_speed[vid] = api.vehicle.getMaxSpeed(vid)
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
            # Speed mode 0: SUMO applies the commanded speed exactly; its stops would override
            # setSpeed (it brakes a train flagged at a stop), so the controller owns dwelling.
            api.vehicle.setSpeedMode(vid, SPEED_MODE_COMMANDED)
            points = {sid: end for sid, _, end in self.route_info[vid]["stations"]}
            self.stop_plan[vid] = [
                (points[st.stoppingPlaceID], st.duration)
                for st in api.vehicle.getStops(vid)
                if st.stoppingPlaceID in points and points[st.stoppingPlaceID] > self.base_m[vid]
            ]
            while api.vehicle.getStops(vid):
                api.vehicle.replaceStop(vid, 0, "")
            self.handed_over.add(vid)

    def _rebuild_arrays(self) -> None:
        """Recompute row indices after vehicles came or went (rare; not per step)."""
        self.row_of = {v: i for i, v in enumerate(self.ids)}
        self.base = np.array([self.base_m[v] for v in self.ids], dtype=float)
        old = {f: i for i, f in enumerate(self.followers)}
        new_followers = [v for v in self.ids if v in self.handed_over]
        keep = [f for f in new_followers if f in old]
        added = [f for f in new_followers if f not in old]
        self.follower_step.resize(np.array([old[f] for f in keep], dtype=int), len(added))
        self.followers = keep + added
        link_of = {f: j for j, f in enumerate(self.followers)}
        if self._delay_model is None:
            self.channel.set_delays(
                DelayEpisodes(
                    [
                        DelayEpisode(link_of[d.follower], d.start_s, d.tau_s, d.end_s)
                        for d in self.scenario.delays
                        if d.follower in link_of
                    ]
                )
            )
        self.follower_max_speed = np.array([self.max_speed[f] for f in self.followers], float)
        self.f_rows = np.array([self.row_of[f] for f in self.followers], dtype=int)
        self.p_rows = np.array(
            [self.row_of.get(self.predecessor_of[f], -1) for f in self.followers], dtype=int
        )
        self._all_real = bool(np.all(self.p_rows >= 0)) and len(self.ids) > 0
        self.speed_profile = SpeedProfile(
            *padded([self.route_info[f]["limits"] for f in self.followers], (np.inf, 0.0))
        )
        # A predecessor that has left the network keeps running, as far as its follower knows,
        # at the speed it left with (at least standing beyond the end of the follower's route):
        # the follower runs out behind it without braking for a phantom stop.
        pred_train = [self._train_of_id(self.predecessor_of[f]) for f in self.followers]
        self.virtual_front = np.array(
            [
                self.route_info[f]["end"]
                + self.scenario.controller.d0_m
                + VIRTUAL_STOP_MARGIN_M
                + t.length_m
                for f, t in zip(self.followers, pred_train, strict=True)
            ],
            dtype=float,
        )
        gone = [self.gone.get(self.predecessor_of[f], (np.nan,) * 3) for f in self.followers]
        self.gone_state = np.array(gone, dtype=float).reshape(len(self.followers), 3).T
        self.has_left = np.isfinite(self.gone_state[0])
        # Heterogeneous convoys: every follower and predecessor has its own vType's physics.
        self.follower_params = train.TrainArrays.stack([self.train_of[f] for f in self.followers])
        self.pred_length_m = np.array([t.length_m for t in pred_train], dtype=float)
        self.pred_emergency_brake = np.array([t.emergency_brake for t in pred_train], dtype=float)
        self.controller.set_followers(
            self.follower_params, self.pred_length_m, self.pred_emergency_brake
        )
        if self.control and self.scenario.station_policy == "sequential":
            self._rebuild_stops()
        self.membership_version += 1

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

    def _rebuild_stops(self) -> None:
        if self.stops is not None:
            for j, f in enumerate(self._stop_followers):
                self._stop_state[f] = (int(self.stops.next[j]), float(self.stops.dwell_until[j]))
        points, dwell = padded([self.stop_plan[f] for f in self.followers], (np.inf, 0.0))
        state = [self._stop_state.get(f, (0, np.nan)) for f in self.followers]
        self.stops = StationStops(
            points,
            dwell,
            self.follower_params.service_brake,
            [s[0] for s in state],
            [s[1] for s in state],
        )
        self._stop_followers = list(self.followers)

    def _update_membership(self) -> None:
        sim = self.api.simulation
        arrived = set(sim.getArrivedIDList())
        departed = sim.getDepartedIDList()
        if not arrived and not departed:
            return
        if arrived:
            preds = set(self.predecessor_of.values())
            for vid in arrived & preds:
                row = self.row_of.get(vid)
                if row is not None and row < len(self.position):
                    state = (self.position[row], self.speed[row], self.time_s - self.dt_s)
                    self.gone[vid] = tuple(float(x) for x in state)
            self.ids = [v for v in self.ids if v not in arrived]
            self.handed_over -= arrived
        for vid in departed:
            self._on_departed(vid)
        self._rebuild_arrays()

    # --- the step -------------------------------------------------------------------------
    def read_state(self) -> None:
        """Positions along the route, speeds, accelerations of every tracked vehicle."""
        res = self.api.vehicle.getAllSubscriptionResults()
        c = self._c
        rows = [res[v] for v in self.ids]
        n = len(rows)
        self.results = rows
        speed = np.fromiter((r[c.VAR_SPEED] for r in rows), float, n)
        distance = np.fromiter((r[c.VAR_DISTANCE] for r in rows), float, n)
        accel = np.fromiter((r[c.VAR_ACCELERATION] for r in rows), float, n)
        # A vehicle in transit (teleporting) reports SUMO's invalid value for all of these:
        # it becomes NaN here, so it never reaches the math or an output as a number.
        invalid = (speed == INVALID) | (distance == INVALID) | (accel == INVALID)
        if invalid.any():
            speed[invalid] = distance[invalid] = accel[invalid] = np.nan
        self.speed, self.position, self.accel = speed, self.base + distance, accel

    def predecessor_state(self):
        """(position, speed, accel) each follower's predecessor sends. One that has left the
        network is a virtual train running on at its last speed (see ``_rebuild_arrays``); one
        that has not departed yet, or is in transit, sends nothing (NaN: a lost packet)."""
        real = self.p_rows >= 0
        if self._all_real:
            r = self.p_rows
            return self.position[r], self.speed[r], self.accel[r], real
        rows = np.where(real, self.p_rows, 0)
        nan = np.full(len(rows), np.nan)
        if len(self.ids):
            pos = np.where(real, self.position[rows], nan)
            v = np.where(real, self.speed[rows], nan)
            a = np.where(real, self.accel[rows], nan)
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
        if not (self.control and self.followers):
            self.last_output = None
            return True
        p_pos, p_v, p_a, _ = self.predecessor_state()
        f_pos, f_v = self.position[self.f_rows], self.speed[self.f_rows]
        # Speed limits: the track's, with the braking curve to every lower limit ahead (at
        # SPEED_CURVE_FRACTION of SB, from where the train is after this step), and the vType's.
        track = self.speed_profile.allowed_speed(
            f_pos, SPEED_CURVE_FRACTION * self.follower_params.service_brake, f_v * self.dt_s
        )
        limit = np.minimum(track, self.follower_max_speed)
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
        set_speed = self.api.vehicle.setSpeed
        for vid, speed in zip(self.followers, v_new.tolist(), strict=True):
            if speed == speed:  # not NaN: a follower without a valid state keeps its command
                set_speed(vid, speed)
        self.last_command_mps = v_new
        self.last_output, self.last_rx = res.out, res.rx
        return True

    # --- measurements ---------------------------------------------------------------------
    def overspeed_mps(self) -> np.ndarray:
        """Speed above the track's limit at its position [m/s] of every controlled follower."""
        if not self.followers:
            return np.zeros(0)
        f = self.f_rows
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
        gap = spacing.gap(self.position[p], self.position[f], self.pred_length_m[real])
        safe = spacing.safe_gap(
            self.speed[f],
            self.speed[p],
            self.follower_params.service_brake[real],
            self.pred_emergency_brake[real],
            self.scenario.controller.d0_m,
        )
        return real, gap, safe
