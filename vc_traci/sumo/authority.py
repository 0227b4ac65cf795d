"""Movement authority: how far each follower may run this step, and the speed limit that
follows from it.

Besides the RBD barrier to its T2T predecessor, a follower must stop before a red rail signal
that binds it and behind any train ahead that is not its predecessor (``docs/coupling.md``
gives the rules and the safety argument). Signal states and SUMO's leaders are read here.
"""

from __future__ import annotations

import operator

import numpy as np

from ..control import kernel
from ..control.speed_limits import SpeedProfile
from .rail_rules import (
    LEADER_LOOKAHEAD_M,
    PROCEED_STATES,
    PROCEEDS,
    SPEED_CURVE_FRACTION,
    STOP_LINE_M,
    SUMO_RAIL_FOLLOW_MARGIN_M,
)

OPENING_ZONE_M = 1500.0  # before a release the follower opens the gap to SUMO's own following
JUNCTION_LOOKAHEAD_M = 1000.0
FEW_PAIRS = 32  # signal_red_pairs: up to this many pairs, a Python loop (measured faster)


class Authority:
    """Signals, trains ahead, and the speed limit of the step for every follower."""

    def __init__(self, vc):
        self.vc = vc
        self._pair_index: dict[tuple[str, int], int] = {}  # (signal, link) -> index, append-only
        self._sig_pairs: list[tuple[str, int]] = []
        self._pair_signal = self._pair_link = np.zeros(0, dtype=np.int64)  # per pair
        self._signal_names: list[str] = []
        self._subscribed_signals: set[str] = set()
        # Vehicles whose SUMO leader is read each step: every train ever handed over (a
        # subscription, once made, keeps reporting; the getters mirror that exactly, and
        # SUMO's state after a step depends on which leaders were asked for). The followers
        # come first, in follower order; what was read, and for which followers.
        self.leader_watch: set[str] = set()
        self._leader_ids: list[str] = []
        self._leader_rows: list[int] = []
        self._leads: list = []
        self._leads_ids: list[str] = []
        self._leads_followers: list[str] = []
        self._leader_of: dict | None = {}
        self.track_limit = None
        self.jn_coord, self.jn_any, self._jn_step = np.zeros((0, 1)), False, None
        self._yielding: set[str] = set()  # followers giving way at a junction, last step
        # Follower-steps that crossed an unsignalled junction before a foe with right of way,
        # too close to it to stop at SB (``junction_authority``).
        self.junction_commits = 0

    def pair_indices(self, signals) -> list[int]:
        """The index of each (signal, link) pair of a route's ``signals``; a new signal is
        watched from now on."""
        pair_index = self._pair_index
        for _, t, k in signals:
            if (t, int(k)) not in pair_index:
                pair_index[(t, int(k))] = len(self._sig_pairs)
                self._sig_pairs.append((t, int(k)))
                if t not in self._subscribed_signals:
                    self.vc.io.watch_signal(t)
                    self._subscribed_signals.add(t)
        return [pair_index[(t, int(k))] for _, t, k in signals]

    def watch_leader(self, vid: str) -> None:
        """``vid`` was handed over: its SUMO leader is read every step from now on."""
        self.vc.io.watch_leader(vid, LEADER_LOOKAHEAD_M)
        self.leader_watch.add(vid)

    def forget(self, vids) -> None:
        """These left the network: their leaders are not read any more."""
        self.leader_watch -= set(vids)

    def watch_leaders(self, followers: list[str], follower_set: set[str]) -> None:
        """The vehicles whose leader is read each step: the followers first, then every other
        train ever handed over."""
        self._leader_ids = followers + list(self.leader_watch - follower_set)
        if self.vc.io.subscribes:
            row_of = self.vc.fleet.row_of
            self._leader_rows = [row_of[v] for v in self._leader_ids]

    def read_leaders(self) -> None:
        """SUMO's leader of every watched vehicle, this step. A follower released or coupled
        later in the step is looked up by name (``leaders``)."""
        ids = self._leader_ids
        self._leads = self.vc.io.leaders(ids, self._leader_rows, LEADER_LOOKAHEAD_M) if ids else []
        self._leads_ids, self._leads_followers, self._leader_of = ids, self.vc.fleet.followers, None

    def on_followers(self, cols: dict, params, dt_s: float) -> None:
        """The follower table changed: its speed limits and signals, and the braking reach."""
        self.speed_profile = SpeedProfile(cols["lim_start"], cols["lim_value"])
        self.sig_coord, self.sig_pair, self.sig_merge = (
            cols["sig_coord"],
            cols["sig_pair"],
            cols["sig_merge"],
        )
        self.track_limit = None
        self.jn_coord = cols["jn_coord"]  # stop lines before unsignalled conflicts [m]
        self.jn_any = bool(np.isfinite(self.jn_coord).any())
        self._jn_step = None  # (time, result) of this step's junction_authority
        self._sig_work = None  # candidate / passed masks of the compiled authority, reused
        # Only signals within the braking reach at maximum speed can bind a step [m].
        b = self._curve_decel = SPEED_CURVE_FRACTION * params.service_brake
        v_max = cols["max_speed"]
        self._signal_reach = v_max * v_max / (2.0 * b) + 2.0 * v_max * dt_s + STOP_LINE_M

    def movement_authority(self, f_pos, f_v, p_pos) -> np.ndarray:
        """Distance [m] each follower may still run: to the first red signal ahead that its
        convoy's leader has not passed (a red signal behind the leader only protects the route
        the convoy holds, except at a merge where another train competes for the junction), and
        to the rear of the nearest train ahead that is not its predecessor, less d0."""
        other, coupled, gap = self.leaders()
        if self.vc.compiled:
            authority = self._signal_authority_compiled(f_pos, p_pos, coupled)
        else:
            authority = self._signal_authority(f_pos, p_pos, coupled)
        if other.any():
            d0 = self.vc.scenario.controller.d0_m
            authority = np.where(other, np.minimum(authority, gap - d0), authority)
        junction = self.junction_authority(f_pos, f_v)
        if junction is not None:
            authority = np.minimum(authority, junction)
        # (No release point: no follower is in an opening zone.)
        opening = (
            coupled & (f_pos >= self.vc.paths.release_at - OPENING_ZONE_M)
            if self.vc.paths.any_release
            else None
        )
        if opening is not None and opening.any():
            # About to be released: open the gap to what SUMO's own following keeps.
            room = gap - SUMO_RAIL_FOLLOW_MARGIN_M - STOP_LINE_M
            authority = np.where(opening, np.minimum(authority, room), authority)
        return authority

    def junction_authority(self, f_pos, f_v) -> np.ndarray | None:
        """Distance [m] to the stop line of each follower's next unsignalled junction where it
        must give way (+inf elsewhere), or None when no follower must.

        A junction no rail signal controls is a merge or crossing at a ``priority`` node
        (``RouteGeometry.conflict_vias``). Within its braking reach of one, a follower asks
        SUMO for the foes approaching it (``getJunctionFoes``) and gives way, as SUMO's
        junction logic says, to each train outside its own convoy that it must respond to
        (where both must respond to each other, to the nearer one); to a SUMO-driven train
        that would reach the conflict before it has cleared it, even where the right of
        way is the follower's; and while a train occupies the junction's crossing lanes. A
        follower that can no longer stop before the stop line at SB goes on (it would stop
        inside the junction), counted in ``junction_commits``. docs/coupling.md gives the
        argument."""
        if not self.jn_any:
            return None
        t = self.vc.time_s
        if self._jn_step is not None and self._jn_step[0] == t:
            return self._jn_step[1]
        rel = self.jn_coord - f_pos[:, None]
        near = np.flatnonzero(((rel > 0.0) & (rel < JUNCTION_LOOKAHEAD_M)).any(axis=1))
        result, yielding = None, set()
        fol, dt = self.vc.fleet.followers, self.vc.dt_s
        sb = self.vc.fleet.follower_params.service_brake
        length, d0 = self.vc.fleet.follower_params.length_m, self.vc.scenario.controller.d0_m
        geometry, occupancy = self.vc.geometry, self.vc.api.lane.getLastStepOccupancy
        for j in near.tolist():
            f = fol[j]
            ahead = rel[j][rel[j] > 0.0]
            convoy = self.vc.coupling.convoy_of(f)
            # Rooms [m] to the stop lines where it must give way: before a junction whose
            # crossing lanes a train still occupies (a foe's rear is in no foe list), and
            # before each conflict with a foe it must respond to.
            rooms = []
            info = self.vc.fleet.route_info[f]
            jn, vias = info.get("junctions", ()), info.get("junction_vias", ())
            for coord, via in zip(jn, vias, strict=True):
                if 0.0 < coord - f_pos[j] < JUNCTION_LOOKAHEAD_M and any(
                    occupancy(lane) > 0.0 for lane in geometry.foe_lanes.get(via, ())
                ):
                    rooms.append(coord - f_pos[j] - STOP_LINE_M)
            for foe in self.vc.io.junction_foes(f, JUNCTION_LOOKAHEAD_M):
                foe_id, ego_dist, foe_dist, ego_exit = foe[0], foe[1], foe[2], foe[3]
                ego_must, foe_must = foe[7], foe[8]
                if foe_id in convoy or self._held_by_a_red(
                    foe_id, foe_dist, info, f_pos[j], ego_dist
                ):
                    continue
                if not ego_must:
                    # Right of way is the follower's, but a SUMO-driven train does not give
                    # way to a train under speed mode 0 in time (seen: it runs into followers
                    # crossing in front of it): give way to one that would reach the conflict
                    # before the follower has cleared it, at their speeds now.
                    if foe_id in self.vc.fleet._follower_set:
                        continue
                    v_foe = max(self.vc.io.speed_of(foe_id), 0.0)
                    clear_s = (ego_exit + length[j] + d0) / max(float(f_v[j]), 0.1)
                    if not v_foe * clear_s > foe_dist:
                        continue
                elif foe_must and foe_dist > ego_dist:
                    continue
                # The junction of this conflict: the last stop line before its point.
                before = ahead[ahead <= ego_dist + 1e-6]
                rooms.append((before.max() if len(before) else ahead.min()) - STOP_LINE_M)
            stop_at = None
            for room in rooms:
                v = float(f_v[j])
                # (Once giving way it keeps giving way: braking to the stop line, it is
                # always about its braking distance from it.)
                if f not in self._yielding and room < v * dt + v * v / (2.0 * float(sb[j])):
                    self.junction_commits += 1
                    continue
                stop_at = room if stop_at is None else min(stop_at, room)
            if stop_at is not None:
                if result is None:
                    result = np.full(len(fol), np.inf)
                result[j] = stop_at
                yielding.add(f)
        self._yielding = yielding
        self._jn_step = (t, result)
        return result

    def _held_by_a_red(self, foe: str, foe_dist_m: float, info: dict, pos_m: float, ego_dist_m):
        """Is ``foe`` held at a red rail signal short of the conflict, while the follower (at
        ``pos_m`` on route ``info``, the conflict ``ego_dist_m`` ahead) is inside the block
        of a signal it passed, which reaches through the conflict? Then SUMO keeps the foe's
        signal red until the follower's block is clear (a driveway through the conflict is
        occupied), and the foe is no foe (SUMO's own junction logic does not count a train
        behind a red either). Giving way to it would wait forever: the foe's signal waits for
        the follower."""
        signals = [s for s, _, _ in info.get("signals", ())]
        if not any(s < pos_m for s in signals) or any(
            pos_m < s < pos_m + ego_dist_m for s in signals
        ):
            return False
        return any(
            dist < foe_dist_m and not PROCEEDS[ord(state[0])] if state else False
            for _, _, dist, state in self.vc.io.next_signals(foe)
        )

    def _signal_red(self, candidates: np.ndarray) -> np.ndarray:
        """Per distinct (signal, link) pair: does it stop a train now? (plus a False pad).
        Only the pairs of ``candidates`` (a mask over ``sig_pair``) are read; the others are
        False."""
        if not self._sig_pairs:
            return np.zeros(1, dtype=bool)
        wanted = np.unique(self.sig_pair[candidates])
        return self.signal_red_pairs(wanted[wanted >= 0])

    def signal_red_pairs(self, wanted: np.ndarray) -> np.ndarray:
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
            pairs, state = self._sig_pairs, self.vc.io.signal_state
            for u in wanted.tolist():  # (a read has no effect: a signal may be read twice)
                t, k = pairs[u]
                red[u] = state(t)[k] not in PROCEED_STATES
            return red
        # Each signal read once; its state string's character at the pair's link, found in
        # all the states joined (one array lookup for every pair).
        read, where = np.unique(self._pair_signal[wanted], return_inverse=True)
        names = self._signal_names
        states = self.vc.io.signal_states([names[i] for i in read.tolist()])
        lengths = np.fromiter(map(len, states), np.int64, len(states))
        link = self._pair_link[wanted]
        if not (link < lengths[where]).all():
            raise IndexError("a signal's state has no link of a pair: its program changed?")
        chars = np.frombuffer("".join(states).encode("latin-1"), dtype=np.uint8)
        red[wanted] = ~PROCEEDS[chars[(np.cumsum(lengths) - lengths)[where] + link]]
        return red

    def _signal_authority(self, f_pos, p_pos, coupled) -> np.ndarray:
        """Distance [m] to the first red signal ahead that binds each follower (numpy)."""
        rel = self.sig_coord - f_pos[:, None]
        ahead = (rel > 0.0) & (rel < self._signal_reach[:, None])
        authority = np.full(len(self.vc.fleet.followers), np.inf)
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
            self.vc.fleet.chained,
            self.vc.fleet.pred_follower,
            self.vc.paths.p_offset,
            self.vc.fleet.chain_depth,
            cand,
            passed,
            need,
        )
        if count <= 0:
            return authority
        red = self.signal_red_pairs(np.flatnonzero(need[:-1]))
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

    def leaders(self):
        """SUMO's leader of each follower on its path within the look-ahead, as masks (another
        train / its predecessor) and the gap to it [m, front to rear, minGap included]."""
        none = ("", 0.0)
        n = len(self.vc.fleet.followers)
        if self._leads_followers is self.vc.fleet.followers:
            leads = self._leads[:n]
            if self.vc.io.subscribes:  # None without a leader (the getters give ("", -1))
                leads = [lead or none for lead in leads]
        else:
            of = self.leader_map()
            leads = [of.get(f) or none for f in self.vc.fleet.followers]
        names, gaps = zip(*leads, strict=True) if n else ((), ())
        gap = np.fromiter(gaps, float, n) + self.vc.fleet.follower_min_gap
        coupled = np.fromiter(map(operator.eq, names, self.vc.fleet.pred_id_list), bool, n)
        other = np.fromiter(map(bool, names), bool, n) & ~coupled
        return other, coupled, gap

    def leader_map(self) -> dict:
        """Follower -> SUMO's leader (id, gap [m]) as read this step (None: no leader)."""
        if self._leader_of is None:
            self._leader_of = dict(zip(self._leads_ids, self._leads, strict=True))
        return self._leader_of

    def _convoy_head(self, p_pos: np.ndarray) -> np.ndarray:
        """Front of each follower's convoy leader [m, in the follower's route frame]: its
        predecessor's position, or, where the predecessor is a follower too, that follower's
        head carried over by the frame offset (a fixed point, at most one pass per train)."""
        head = p_pos
        if self.vc.fleet.chain_depth:
            idx = np.where(self.vc.fleet.chained, self.vc.fleet.pred_follower, 0)
            for _ in range(self.vc.fleet.chain_depth):
                head = np.where(self.vc.fleet.chained, head[idx] + self.vc.paths.p_offset, p_pos)
        return head

    def _rivals(self, contested: np.ndarray) -> np.ndarray:
        """For red contested signals (merges, crossings, tracks used both ways) a follower
        would pass behind its predecessor: True where a train outside the convoy competes
        for the block (SUMO's rival and priority vehicles) or holds it (its blocking ones)."""
        out = np.zeros_like(contested)
        tl = self.vc.api.trafficlight
        for j, k in zip(*np.nonzero(contested), strict=True):
            t, link = self._sig_pairs[self.sig_pair[j, k]]
            convoy = self.vc.coupling.convoy_of(self.vc.fleet.followers[j])
            rivals = set(tl.getRivalVehicles(t, link)) | set(tl.getPriorityVehicles(t, link))
            rivals |= set(tl.getBlockingVehicles(t, link))
            out[j, k] = bool(rivals - convoy)
        return out

    def speed_profile_arrays(self) -> tuple:
        """The compiled speed limit's inputs that change only with the follower table."""
        prof = self.speed_profile
        return prof.starts_m, prof._ends, prof._limits_sq, prof.limits_mps, self._curve_decel

    def speed_limit(self, f_pos, f_v, authority) -> np.ndarray:
        """The speed limit of the step [m/s]: the track's, with the braking curve to every
        lower limit ahead (at SPEED_CURVE_FRACTION of SB, from where the train is after this
        step), the vType's, and the braking curve to the end of the movement authority. Also
        keeps the track limit in force at each follower (``_track_limit``, for overspeed)."""
        b = self._curve_decel
        if self.vc.compiled:
            starts, ends, limits_sq, limits, _ = self.speed_profile_arrays()
            limit, self.track_limit = np.empty(len(f_pos)), np.empty(len(f_pos))
            kernel.speed_limits(
                f_pos,
                f_v,
                starts,
                ends,
                limits_sq,
                limits,
                b,
                self.vc.fleet.follower_max_speed,
                authority,
                self.vc.dt_s,
                limit,
                self.track_limit,
            )
            return limit
        self.track_limit = None
        track = self.speed_profile.allowed_speed(f_pos, b, f_v * self.vc.dt_s)
        limit = np.minimum(track, self.vc.fleet.follower_max_speed)
        if np.isfinite(authority).any():
            room = np.maximum(authority - f_v * self.vc.dt_s, 0.0)
            limit = np.minimum(limit, np.sqrt(2.0 * b * room))
        return limit
