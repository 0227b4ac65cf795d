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

Each step, after SUMO has moved, the listener runs its parts in a fixed order (``step``):

1. ``fleet`` (:mod:`.fleet`): trains that came and went; their rows and the follower table;
2. ``readings`` (:mod:`.readings`): every tracked vehicle's position and speed; the leaders
   (``authority``) and route changes (``paths``) read with them;
3. ``coupling`` (:mod:`.coupling`): dynamic couplings, releases; ``turnbacks``
   (:mod:`.turnback`): convoys that turn back as one (``coupling.turnback = "convoy"``);
   ``holds`` (:mod:`.holds`): a convoy's leader holds at a platform for its trains;
4. ``paths`` (:mod:`.paths`): predecessors in their followers' route frames, divergences;
5. ``authority`` (:mod:`.authority`): red signals and trains ahead, the step's speed limit;
6. the control step (:class:`vc_traci.control.follower_step.FollowerStep`): each predecessor's
   packet (p, v, a) through the T2T channel, all followers' QPs in one batch, the force
   integrated through the Davis model (1)-(2) with SUMO's Euler update, and ``plans``
   (:mod:`.stop_plans`) for the followers' own stops;
7. commands: the new speed by ``setSpeed`` under speed mode 0 (every check off: SUMO then
   applies exactly the commanded speed in the next step), sent only when it changed.

Steps 5-7 run as ``fused`` (:mod:`.fused`: two compiled calls) in the common step, and as the
parts' own methods (``_control``) otherwise; both compute the same.

Leaders stay with SUMO (Rail model, stops, signals). A follower whose predecessor has left the
network follows a virtual stopped train just beyond the end of its route, so it runs out and
leaves too.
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
from ..errors import ConfigError
from . import kernels, vehicle_io
from .authority import Authority
from .coupling import COUPLING_COLUMNS, Coupling
from .fleet import Fleet
from .fused import FusedStep
from .holds import ConvoyHolds
from .moves import UserMoves
from .paths import Paths
from .rail_rules import INVALID, TELEPORT_OPTIONS
from .readings import Readings
from .routes import RouteGeometry
from .stop_plans import StopPlans
from .turnback import ConvoyTurnbacks

__all__ = ["COUPLING_COLUMNS", "INVALID", "TELEPORT_OPTIONS", "VirtualCouplingListener"]
_log = logging.getLogger(__name__)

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


def _check_euler_update(api, source: str | None = None) -> None:
    """The Rail model, and the listener's test for trains moved by someone else (an odometer
    advances by exactly speed * dt a step), need SUMO's default semi-implicit Euler update."""
    try:
        ballistic = str(api.simulation.getOption("step-method.ballistic")).lower() == "true"
    except api.TraCIException:
        return
    if ballistic:
        raise ConfigError(
            "step-method.ballistic",
            "is true: SUMO's Rail model and vc_traci need the default Euler update; remove it",
            source,
        )


def _part(part: str, name: str, doc: str | None = None) -> property:
    """A read-only attribute of the listener that lives in one of its parts."""
    return property(lambda self: getattr(getattr(self, part), name), doc=doc)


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
    step instead of only when it changed (SUMO holds a command until it is changed);
    ``routes_can_change=False`` promises that only SUMO's rerouting devices change routes;
    ``others_may_stop=False`` promises that no one else gives followers SUMO stops (``run``:
    its loop runs no user code), sparing a look at each follower's stops every step (0.3 us a
    follower on libsumo).
    """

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
        others_may_stop: bool = True,
    ):
        super().__init__()
        self.api = api
        self.scenario = scenario
        self.control = control
        self.dt_s = api.simulation.getDeltaT()
        self.geometry = RouteGeometry(api)
        self.io = vehicle_io.make_reader(api, io)
        if control:
            _check_no_teleports(api, str(scenario.sumocfg))
            _check_euler_update(api, str(scenario.sumocfg))
        # sumo-gui: every train of a convoy in its convoy's colour (the view's "given colour").
        colour_of = {}
        if colour_convoys:
            for k, convoy in enumerate(scenario.convoys):
                for t in convoy:
                    colour_of[t] = CONVOY_COLOURS[k % len(CONVOY_COLOURS)]
        episodes = [DelayEpisode(0, d.start_s, d.tau_s, d.end_s) for d in scenario.delays]
        self._delay_model = delay_model
        self._delay_followers = {d.follower for d in scenario.delays}
        channel = T2TChannel(
            0, self.dt_s, delay_model if delay_model is not None else DelayEpisodes(episodes)
        )
        controller = FollowerController(scenario.controller, train.TrainArrays.stack([]), [], [])
        self.follower_step = FollowerStep(controller, channel, compiled=compiled)
        self.compiled = self.follower_step.compiled
        self.channel, self.controller = channel, controller
        self.follower_steps = 0  # follower-steps controlled (benchmarks)
        self.last_output: ControlOutput | None = None
        self.last_rx = None
        self.last_command_mps = np.zeros(0)
        self._resend: set[str] = set()  # followers whose command SUMO dropped
        self._resend_every_step = resend_every_step
        self.foreign_commands = 0  # follower-steps moved by a command the listener did not send
        self._foreign_reported: set[str] = set()
        self.time_s = 0.0
        self._others_may_stop = others_may_stop
        self.skipped_steps = 0  # SUMO steps run without this listener (simulationStep(t))
        self._stepped_at_s: float | None = None
        # The parts, each with its own state; ``step`` runs them in order.
        self.readings = Readings(self)
        self.moves = UserMoves(self)
        self.fleet = Fleet(self, colour_of)
        self.paths = Paths(self, routes_can_change)
        self.authority = Authority(self)
        self.coupling = Coupling(self)
        self.turnbacks = ConvoyTurnbacks(self)
        self.plans = StopPlans(self)
        self.holds = ConvoyHolds(self)
        self.fused = FusedStep(self)
        self.fleet.rebuild()

    # --- the step -------------------------------------------------------------------------
    def step(self, t=0) -> bool:
        self.time_s = self.api.simulation.getTime()
        self._note_skipped_steps()
        fleet, paths, coupling = self.fleet, self.paths, self.coupling
        fleet.update_membership()
        routes = self.readings.read()
        self.authority.read_leaders()  # SUMO's state after a step depends on which were read
        paths.note_routes(*routes)
        coupling.look_for_couplings()
        self.turnbacks.update()
        self.holds.update()
        if not (self.control and fleet.followers):
            self.last_output = None
            self._resend.clear()
            return True
        if self._others_may_stop:
            self._override_foreign_stops(self.fleet.followers)
        coupling.release_left_elsewhere()
        # Paths before control: a release rebuilds the arrays, so look again (each pass
        # releases at least one follower or ends).
        for _ in range(len(fleet.followers) + 1):
            if paths.offsets_dirty:
                paths.update()
            before = len(fleet.followers)
            if paths.any_release:
                coupling.release_diverging()
            if len(fleet.followers) == before and paths.any_diverge:
                coupling.release_lagging()  # after the planned releases: they come first
            if len(fleet.followers) == before and not paths.offsets_dirty:
                break
        if not fleet.followers:
            self.last_output = None
            return True
        if paths.any_cross:
            paths.refresh_offsets()
        if self.fused.applies():
            self.fused.run()  # the same section in two compiled calls (``fused``)
            return True
        self._override_foreign_commands()
        p_pos, p_v, p_a, _ = self.readings.predecessor_state()
        f_pos, f_v = self.readings.position[fleet.f_rows], self.readings.speed[fleet.f_rows]
        stops = self.plans.stops
        cap = None if stops is None else stops.update(self.time_s, f_pos, f_v)
        self._control(f_pos, f_v, p_pos, p_v, p_a, cap)
        return True

    def _control(self, f_pos, f_v, p_pos, p_v, p_a, accel_cap_mps2) -> None:
        """Movement authority, speed limit, the follower step and the commands (the general
        path; ``fused`` runs the common case)."""
        # Movement authority: brake at SB to stop before its end (a speed limit of 0 there).
        authority = self.authority.movement_authority(f_pos, f_v, p_pos)
        limit = self.authority.speed_limit(f_pos, f_v, authority)
        res = self.follower_step.step(
            self.time_s,
            f_pos,
            f_v,
            p_pos,
            p_v,
            p_a,
            speed_limit_mps=limit,
            accel_cap_mps2=accel_cap_mps2,
        )
        self.follower_steps += len(self.fleet.followers)
        self._command(res.speed_next_mps)
        self.last_output, self.last_rx = res.out, res.rx

    def _command(self, v_new: np.ndarray) -> None:
        """setSpeed holds until changed (speed mode 0 applies it exactly every step), so only a
        changed command is sent. NaN: a follower without a valid state keeps its command."""
        fleet = self.fleet
        if self._resend_every_step:  # the reference behaviour
            changed = np.flatnonzero(v_new == v_new)
        else:
            changed = v_new != fleet.sent_mps
            if self._resend:
                changed |= np.fromiter((f in self._resend for f in fleet.followers), bool)
                self._resend.clear()
            changed = np.flatnonzero(changed)
        if len(changed):
            speeds = v_new[changed]
            valid = speeds == speeds
            if not valid.all():
                changed, speeds = changed[valid], speeds[valid]
            set_speed, fol = self.io.set_speed, fleet.followers
            for j, speed in zip(changed.tolist(), speeds.tolist(), strict=True):
                set_speed(fol[j], speed)
            fleet.sent_mps[changed] = speeds
        self.last_command_mps = v_new

    def _note_skipped_steps(self) -> None:
        """A step listener runs once per ``simulationStep`` call: ``simulationStep(t)`` runs
        SUMO to ``t`` with the followers on their last commands, uncontrolled. Counted in
        ``skipped_steps`` and reported once; nothing can undo it."""
        last, self._stepped_at_s = self._stepped_at_s, self.time_s
        if last is None:
            return
        skipped = round((self.time_s - last) / self.dt_s) - 1
        if skipped > 0:
            if not self.skipped_steps:
                _log.warning(
                    "simulationStep ran %d SUMO steps up to t = %.1f s without the listener: "
                    "the followers were not controlled in them (step one step at a time)",
                    skipped + 1,
                    self.time_s,
                )
            self.skipped_steps += skipped

    def _override_foreign_stops(self, followers) -> None:
        """SUMO's stops override setSpeed even under speed mode 0 (from rest SUMO may start a
        follower toward its stop; a follower released there may meet a red it cannot stop
        for): a stop someone else gave a follower (``setStop``, ``setBusStop``) is removed
        before SUMO's next step, counted in ``foreign_commands`` and reported once. The
        listener's own followers have none (taken at the hand-over). Stop the leader: the
        convoy stops with it."""
        get_stops, fleet = self.api.vehicle.getStops, self.fleet
        for f in followers:
            # (A new route still to be taken, inside a junction, brings its stops along.)
            if get_stops(f, 1) and fleet.route_ids[fleet.row_of[f]] != "":
                self.plans.remove_sumo_stops(f)
                self.foreign_commands += 1
                self._report_foreign(
                    f,
                    "%s was given a SUMO stop by someone else at t = %.1f s: removed (the "
                    "controller drives it; stop its convoy's leader instead)",
                )

    def _override_foreign_commands(self) -> None:
        """Under speed mode 0 a follower moves at exactly the speed last commanded; moving at
        another one, it was commanded by someone else (``setSpeed``, ``slowDown`` from the
        user's loop). That command is overridden now (the listener's is sent again), counted
        in ``foreign_commands`` and reported once per follower; one that was given a SUMO stop
        loses it (``_override_foreign_stops``)."""
        sent = self.fleet.sent_mps
        if not len(sent):
            return
        v = self.readings.speed[self.fleet.f_rows]
        foreign = (v != sent) & (sent == sent) & (v == v)
        if not foreign.any():
            return
        fol = self.fleet.followers
        # (Not those whose command SUMO dropped: a new route.)
        rows = [j for j in np.flatnonzero(foreign).tolist() if fol[j] not in self._resend]
        ids = [fol[j] for j in rows]
        self.foreign_commands += len(ids)
        if not self._others_may_stop:  # (a stop would keep it off its command)
            self._override_foreign_stops(ids)
        for j, f in zip(rows, ids, strict=True):
            self._report_foreign(
                f,
                "%s was commanded by someone else at t = %.1f s (speed %.3f m/s, commanded "
                "%.3f m/s): overridden",
                float(v[j]),
                float(sent[j]),
            )
        self._resend.update(ids)

    def _report_foreign(self, f: str, message: str, *args) -> None:
        """A logging warning, once per follower: ``message`` % (f, time, *args)."""
        if f not in self._foreign_reported:
            self._foreign_reported.add(f)
            _log.warning(message, f, self.time_s, *args)

    def resend(self, vids) -> None:
        """SUMO dropped these vehicles' speed commands (a new route): send them again."""
        self._resend.update(vids)

    def followers_changed(self, cols: dict) -> None:
        """The fleet's follower table changed (``cols``): the T2T links, the controller and the
        parts that hold per-follower state follow it."""
        fleet = self.fleet
        if self._delay_model is None and self._delay_followers:
            delayed = self._delay_followers
            link_of = {f: j for j, f in enumerate(fleet.followers) if f in delayed}
            self.channel.set_delays(
                DelayEpisodes(
                    [
                        DelayEpisode(link_of[d.follower], d.start_s, d.tau_s, d.end_s)
                        for d in self.scenario.delays
                        if d.follower in link_of
                    ]
                )
            )
        self.authority.on_followers(cols, fleet.follower_params, self.dt_s)
        self.paths.on_followers(len(fleet.followers))
        self.controller.set_followers(
            fleet.follower_params, fleet.pred_length_m, fleet.pred_emergency_brake
        )
        self.plans.on_followers()

    # --- measurements ---------------------------------------------------------------------
    @property
    def infeasible_steps(self) -> int:
        return self.follower_step.infeasible_steps

    @property
    def ride(self):
        """Followers' ride record: max deceleration, steps beyond SB, max jerk."""
        return self.follower_step.ride

    def overspeed_mps(self) -> np.ndarray:
        """Speed above the track's limit at its position [m/s] of every controlled follower."""
        if not self.fleet.followers:
            return np.zeros(0)
        f, speed, limit = self.fleet.f_rows, self.readings.speed, self.authority.track_limit
        if limit is not None and len(limit) == len(f):
            return speed[f] - limit  # computed by the step, at these positions
        return speed[f] - self.authority.speed_profile.limit_at(self.readings.position[f])

    def step_extremes(self) -> tuple[float, bool, float, bool]:
        """(least RBD margin [m], whether there is one, greatest overspeed [m/s], whether there
        is one) over this step's followers: of ``rbd_margins`` and ``overspeed_mps``, computed
        by the fused step where it ran."""
        if self.fused.extremes_time_s == self.time_s:
            return self.fused.extremes
        low, any_low = kernels.extreme(self.rbd_margins(), False)
        high, any_high = kernels.extreme(self.overspeed_mps(), True)
        return low, any_low, high, any_high

    def rbd_margins(self) -> np.ndarray:
        """True gap - safe gap (5) [m] of every follower whose predecessor is on the network."""
        if not self.fleet.followers:
            return np.zeros(0)
        out, rx = self.last_output, self.last_rx
        if self.fleet.all_real and out is not None and not rx.stale.any():
            # Fresh packets are this step's true states: the controller's deviation is the margin.
            return out.deviation_m
        _, gap, safe = self.true_spacing()
        return gap - safe

    def true_spacing(self):
        """(follower indices with a real predecessor, true gap (4), safe gap (5)) [m]."""
        fleet, position, speed = self.fleet, self.readings.position, self.readings.speed
        real = fleet.p_rows >= 0
        if real.any():
            state_ok = np.isfinite(position) & np.isfinite(speed)
            rows = np.where(real, fleet.p_rows, 0)
            real &= state_ok[rows] & state_ok[fleet.f_rows]
        real = np.flatnonzero(real)
        f, p = fleet.f_rows[real], fleet.p_rows[real]
        p_pos = position[p] + self.paths.p_offset[real]
        gap = spacing.gap(p_pos, position[f], fleet.pred_length_m[real])
        safe = spacing.safe_gap(
            speed[f],
            speed[p],
            fleet.follower_params.service_brake[real],
            fleet.pred_emergency_brake[real],
            self.scenario.controller.d0_m,
        )
        return real, gap, safe

    # --- what the recorder, the watch and a user's loop read ------------------------------
    ids = _part("fleet", "ids", "Tracked vehicles, in row order.")
    row_of = _part("fleet", "row_of")
    followers = _part("fleet", "followers", "Followers under control, in link order.")
    f_rows = _part("fleet", "f_rows")
    p_rows = _part("fleet", "p_rows")
    position = _part(
        "readings", "position", "Every tracked vehicle's position along its route [m], this step."
    )
    speed = _part("readings", "speed", "Every tracked vehicle's speed [m/s], this step.")
    predecessor_of = _part("fleet", "predecessor_of")
    base_m = _part("fleet", "base_m")
    route_info = _part("fleet", "route_info")
    train_of = _part("fleet", "train_of")
    rows_version = _part("fleet", "rows_version")
    rows_change = _part("fleet", "rows_change")
    membership_version = _part("fleet", "membership_version")
    membership_events = _part("fleet", "membership_events")
    membership_wall_s = _part("fleet", "membership_wall_s")
    membership_vehicles = _part("fleet", "membership_vehicles")
    route_version = _part("paths", "route_version")
    rerouted = _part("paths", "rerouted")
    routes_can_change = _part("paths", "routes_can_change")
    unexpected_route_changes = _part("paths", "unexpected_route_changes")
    coupling_events = _part("coupling", "coupling_events")

    @property
    def accel(self) -> np.ndarray:
        """Acceleration of every tracked vehicle [m/s^2] (read when asked)."""
        return self.readings.accel_of(np.arange(len(self.fleet.ids)))
