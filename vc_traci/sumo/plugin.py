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

from .. import spacing, train
from ..channel import DelayEpisode, DelayEpisodes, T2TChannel
from ..config import Scenario
from ..controller import ControlOutput, FollowerController
from ..errors import ConfigError
from ..speed_limits import SpeedProfile
from ..stopping import StationStops
from .routes import RouteGeometry, padded

_log = logging.getLogger(__name__)

SPEED_MODE_COMMANDED = (
    0  # bits 0-4 off: no safe speed, accel/decel limits, right of way, red lights
)
VIRTUAL_STOP_MARGIN_M = 1.0  # virtual stopped predecessor: rear d0 + this beyond route end
SPEED_CURVE_FRACTION = 0.9  # braking curves to lower limits at 0.9 SB: slack for the step


class VirtualCouplingListener(StepListener):
    """A TraCI step listener running every VC follower of ``scenario`` in one batch.

    With ``control=False`` it only tracks vehicles (the ``--no-vc`` baseline uses the same
    reads, so timings compare like with like).
    """

    def __init__(self, api, scenario: Scenario, control: bool = True):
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
        self.predecessor_of = scenario.predecessor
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
        self.channel = T2TChannel(0, self.dt_s, DelayEpisodes(episodes))
        self.controller = FollowerController(
            scenario.controller, train.TrainArrays.stack([]), [], []
        )
        self.membership_version = 0
        self.last_output: ControlOutput | None = None
        self.last_rx = None
        self.infeasible_steps = 0
        self.time_s = 0.0
        self._rebuild_arrays()

    # --- membership -----------------------------------------------------------------------
    def _on_departed(self, vid: str) -> None:
        api = self.api
        api.vehicle.subscribe(vid, self._vars)
        self.ids.append(vid)
        self.base_m[vid] = api.vehicle.getLanePosition(vid)
        self.max_speed[vid] = api.vehicle.getMaxSpeed(vid)
        self.route_info[vid] = self.geometry.route(tuple(api.vehicle.getRoute(vid)))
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
        self.channel.resize(np.array([old[f] for f in keep], dtype=int), len(added))
        self.followers = keep + added
        link_of = {f: j for j, f in enumerate(self.followers)}
        self.channel.delays = DelayEpisodes(
            [
                DelayEpisode(link_of[d.follower], d.start_s, d.tau_s, d.end_s)
                for d in self.scenario.delays
                if d.follower in link_of
            ]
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
        # Virtual stopped predecessor beyond the route end, for followers whose one has left.
        self.virtual_front = np.array(
            [
                self.route_info[f]["end"]
                + self.scenario.controller.d0_m
                + VIRTUAL_STOP_MARGIN_M
                + self.train_of[self.predecessor_of[f]].length_m
                for f in self.followers
            ],
            dtype=float,
        )
        # Heterogeneous convoys: every follower and predecessor has its own vType's physics.
        self.follower_params = train.TrainArrays.stack([self.train_of[f] for f in self.followers])
        preds = [self.train_of[self.predecessor_of[f]] for f in self.followers]
        self.pred_length_m = np.array([t.length_m for t in preds], dtype=float)
        self.pred_emergency_brake = np.array([t.emergency_brake for t in preds], dtype=float)
        self.controller.set_followers(
            self.follower_params, self.pred_length_m, self.pred_emergency_brake
        )
        if self.control and self.scenario.station_policy == "sequential":
            self._rebuild_stops()
        self.membership_version += 1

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
        self.speed = np.fromiter((r[c.VAR_SPEED] for r in rows), float, n)
        self.position = self.base + np.fromiter((r[c.VAR_DISTANCE] for r in rows), float, n)
        self.accel = np.fromiter((r[c.VAR_ACCELERATION] for r in rows), float, n)

    def predecessor_state(self):
        """(position, speed, accel) of each follower's predecessor; virtual stop if gone."""
        real = self.p_rows >= 0
        if self._all_real:
            r = self.p_rows
            return self.position[r], self.speed[r], self.accel[r], real
        rows = np.where(real, self.p_rows, 0)
        if len(self.ids) == 0:
            return self.virtual_front, np.zeros(0), np.zeros(0), real
        pos = np.where(real, self.position[rows], self.virtual_front)
        v = np.where(real, self.speed[rows], 0.0)
        a = np.where(real, self.accel[rows], 0.0)
        return pos, v, a, real

    def step(self, t=0) -> bool:
        self.time_s = self.api.simulation.getTime()
        self._update_membership()
        self.read_state()
        if not (self.control and self.followers):
            self.last_output = None
            return True
        p_pos, p_v, p_a, _ = self.predecessor_state()
        self.channel.send(self.time_s, p_pos, p_v, p_a)
        rx = self.channel.receive(self.time_s)
        f_pos, f_v = self.position[self.f_rows], self.speed[self.f_rows]
        # Speed limits: the track's, with the braking curve to every lower limit ahead (at
        # SPEED_CURVE_FRACTION of SB, from where the train is after this step), and the vType's.
        track = self.speed_profile.allowed_speed(
            f_pos, SPEED_CURVE_FRACTION * self.follower_params.service_brake, f_v * self.dt_s
        )
        limit = np.minimum(track, self.follower_max_speed)
        out = self.controller.step(
            f_pos,
            f_v,
            rx.position_m,
            rx.speed_mps,
            rx.accel_mps2,
            rx.stale,
            speed_limit_mps=limit,
            dt_s=self.dt_s,
            accel_cap_mps2=None
            if self.stops is None
            else self.stops.update(self.time_s, f_pos, f_v),
        )
        accel = (out.force_n - out.resistance_n) / self.follower_params.mass_kg  # (1)
        v_new = np.maximum(f_v + accel * self.dt_s, 0.0)
        set_speed = self.api.vehicle.setSpeed
        for vid, speed in zip(self.followers, v_new.tolist(), strict=False):
            set_speed(vid, speed)
        self.last_command_mps = v_new
        self.infeasible_steps += int(np.count_nonzero(~out.feasible))
        self.last_output, self.last_rx = out, rx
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
        real = np.flatnonzero(self.p_rows >= 0)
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
