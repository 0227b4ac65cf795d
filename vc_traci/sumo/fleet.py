"""The fleet: which trains are on the network, their rows, and the follower table.

Every tracked vehicle has a row in the listener's per-vehicle arrays, in departure order; a
follower has a row in the follower table (its route's speed limits and signals, its train's
and its predecessor's physics). Departures and arrivals change only the rows that changed:
kept rows are numpy takes, only new and changed followers' rows are computed.
"""

from __future__ import annotations

import time

import numpy as np

from ..control import train
from ..errors import ConfigError
from .routes import widen

VIRTUAL_STOP_MARGIN_M = 1.0  # virtual stopped predecessor: rear d0 + this beyond route end
LEFT_ELSEWHERE_M = 50.0  # a predecessor leaving farther than this before its follower's end
# Devices that change a vehicle's route during the run (``has.<device>.device``).
ROUTING_DEVICES = ("rerouting", "taxi")


class Rows:
    """vid -> row of the fleet's arrays. Rows follow departure order, so the departure numbers
    are sorted and a lookup is a binary search: nothing to rebuild when vehicles come or go."""

    def __init__(self, fleet):
        self._fleet = fleet

    def get(self, vid: str, default=None):
        seq = self._fleet._seq_of.get(vid)
        if seq is None:
            return default
        order = self._fleet._seq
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
    "jn_coord": (float, np.inf),  # stop lines before unsignalled conflicts (routes.py)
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


class Fleet:
    """Trains on the network (rows, static data, who follows whom) and the follower table.

    ``on_departed`` and ``update_membership`` keep the rows; ``rebuild`` brings the follower
    table up to date after followers were handed over or dropped, rerouted, or their
    predecessors came or went, then tells the listener (``followers_changed``).
    """

    def __init__(self, vc, colour_of: dict):
        self.vc = vc
        scenario = vc.scenario
        self._colour_of = colour_of  # sumo-gui: a convoy's colour per train
        self.predecessor_of = scenario.predecessor
        self.follower_of: dict[str, str] = {}  # predecessor -> its follower (one at most)
        # A predecessor that has left the network: its last state (position, speed, time).
        self.gone: dict[str, tuple[float, float, float]] = {}
        # Tracked vehicles (all on the network) and their static data.
        self.ids: list[str] = []
        self.base_m: dict[str, float] = {}  # depart lane position
        self.max_speed: dict[str, float] = {}  # vType maxSpeed [m/s]
        self.min_gap: dict[str, float] = {}  # vType minGap [m] (SUMO's leader gap excludes it)
        self.train_of: dict[str, train.TrainParams] = {}  # by vehicle, from its vType (kept)
        self.route_info: dict[str, dict] = {}
        self.route_id_of: dict[str, str] = {}
        self.route_index_of: dict[str, int] = {}  # at departure (a rerouter may keep the id)
        self.route_ids: list[str] = []  # per row, as last read
        self.route_index = np.zeros(0)
        # Rows follow departure order: each vehicle's departure number (``_seq_of``) makes
        # ``row_of`` a binary search over ``_seq``, with nothing to rebuild when vehicles come
        # or go.
        self._seq_of: dict[str, int] = {}
        self._next_seq = 0
        self._seq = np.zeros(0, dtype=np.int64)
        self.base = np.zeros(0)
        self.row_of = Rows(self)
        self.rows_version = 0  # tracked rows changed (arrivals, departures)
        self.rows_change: tuple | None = None  # (kept rows mask, vehicles appended) of the last
        # Followers under control, in link order.
        self.followers: list[str] = []
        self.handed_over: set[str] = set()
        # Followers whose row changes in place (a new route, its predecessor came or went),
        # and those handed over or dropped since the last rebuild.
        self.dirty: set[str] = set()
        self._added: list[str] = []
        self._dropped: set[str] = set()
        self.sent_mps = np.zeros(0)  # the speed each follower was last commanded (NaN: none)
        self._f_cols = _empty_columns()
        self._follower_set: set[str] = set()
        self.membership_version = 0
        # Cost counters (benchmarks): steps with vehicles coming or going and the wall time [s]
        # their bookkeeping took.
        self.membership_events = 0
        self.membership_wall_s = 0.0
        self.membership_vehicles = 0  # vehicles that came or went in those steps
        self.removed_by_others = 0  # vehicles removed by the user's loop (or another client)

    def enlist(self, vid: str) -> None:
        """``vid`` becomes a follower at the next ``rebuild``."""
        self._added.append(vid)
        self._dropped.discard(vid)

    def on_departed(self, vid: str) -> None:
        api = self.vc.api
        self.vc.io.track(vid)
        self.ids.append(vid)
        self._seq_of[vid] = self._next_seq
        self._next_seq += 1
        self.route_info[vid] = self.vc.geometry.route(tuple(api.vehicle.getRoute(vid)))
        if vid in self.follower_of:  # its follower now has a predecessor on the network
            self.dirty.add(self.follower_of[vid])
        self.route_id_of[vid] = api.vehicle.getRouteID(vid)
        if not self.vc.paths.routes_can_change and any(
            api.vehicle.getParameter(vid, f"has.{device}.device") == "true"
            for device in ROUTING_DEVICES
        ):
            self.vc.paths.route_watch.add(vid)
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
        self.train_of[vid] = self.vc.scenario.train_for(vtype)
        if self.vc.control and vid in self.predecessor_of:
            length, expected = api.vehicle.getLength(vid), self.train_of[vid].length_m
            if abs(length - expected) > 1e-6:
                raise ConfigError(
                    f"trains.{vtype}.length_m"
                    if vtype in self.vc.scenario.trains
                    else "train.length_m",
                    f"{expected} m but SUMO's vehicle {vid!r} (vType {vtype!r}) is {length} m long",
                    str(self.vc.scenario.config_file),
                )
            self.vc.coupling.check_entry(vid)
            self.vc.coupling.hand_over(vid, self.base_m[vid])

    def rebuild(self) -> None:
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
        self.vc.follower_step.resize(kept, len(added))
        # The speed each follower was last commanded (SUMO holds it); NaN: none yet.
        self.sent_mps = np.concatenate([self.sent_mps[kept], np.full(len(added), np.nan)])
        if len(kept) != len(old_followers):
            self.followers = [old_followers[j] for j in kept.tolist()]
        else:
            self.followers = list(old_followers)
        self.followers += added
        self._follower_set = current | set(added)
        self.vc.paths.resize(kept, len(added))
        if len(kept) != len(old_followers):
            cols = self._f_cols = {k: v[kept] for k, v in self._f_cols.items()}
        else:  # nothing dropped: the columns as they are (a take would copy every row)
            cols = self._f_cols = dict(self._f_cols)
        new = set(added)
        dirty = [f for f in self.dirty if f in self._follower_set and f not in new]
        self.dirty = set()
        if dirty:
            # Their rows among the kept ones, found by departure number (C speed, not a dict of
            # every follower: a change costs what changed).
            seqs = np.fromiter((self._seq_of[f] for f in dirty), np.int64, len(dirty))
            at = np.flatnonzero(np.isin(cols["f_seq"], seqs))
            index = dict(zip(cols["f_seq"][at].tolist(), at.tolist(), strict=True))
            for f in dirty:
                _set_row(cols, index[self._seq_of[f]], self._follower_row(f))
        if added:
            _append_rows(cols, [self._follower_row(f) for f in added])
        self.vc.authority.watch_leaders(self.followers, self._follower_set)
        self._derive_follower_arrays()

    def _follower_row(self, f: str) -> dict:
        """Everything about follower ``f`` that changes only with its route, its predecessor
        or the predecessor's route: one row of the follower arrays."""
        info, pred = self.route_info[f], self.predecessor_of[f]
        pred_info = self.route_info.get(pred)
        ft, pt = self.train_of[f], self.train_of_id(pred)
        signals = info["signals"]
        pairs = self.vc.authority.pair_indices(signals)
        merges = self.vc.geometry.contested_signals
        gone = self.gone.get(pred, (np.nan,) * 3)
        row = {
            "f_seq": self._seq_of[f],
            "p_seq": self._seq_of[pred] if pred in self.row_of else -1,
            "max_speed": self.max_speed[f],
            "min_gap": self.min_gap[f],
            "pred_id": pred,
            "same_route": pred_info is info,
            # One route that passes no edge twice: one frame, offset 0 (``Paths.update``).
            "simple": pred_info is info and not info["repeats"],
            # A predecessor that has left the network keeps running, as far as its follower
            # knows, at the speed it left with (at least standing beyond the end of the
            # follower's route): the follower runs out behind it without braking for a phantom
            # stop.
            "virtual_front": info["end"]
            + self.vc.scenario.controller.d0_m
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
            "sig_pair": pairs,
            "sig_merge": [(t, int(k)) in merges for _, t, k in signals],
            "jn_coord": info.get("junctions", []),
        }
        for name in train.TrainArrays._fields:
            row[name] = getattr(ft, name)
        return row

    def _derive_follower_arrays(self) -> None:
        """The arrays the step uses, from the follower columns (numpy only)."""
        cols, n = self._f_cols, len(self.followers)
        self.follower_max_speed = cols["max_speed"]
        self.follower_min_gap = cols["min_gap"]
        self._pred_ids = cols["pred_id"]
        self.pred_id_list = self._pred_ids.tolist()
        self.simple = cols["simple"]
        self.same_route = cols["same_route"]
        self.virtual_front = cols["virtual_front"]
        self.gone_state = np.vstack([cols["gone0"], cols["gone1"], cols["gone2"]])
        self.has_left = np.isfinite(self.gone_state[0])
        self.f_rows = self.rows_of_seq(cols["f_seq"])
        self.p_rows = self.rows_of_seq(cols["p_seq"])
        self.all_real = bool(np.all(self.p_rows >= 0)) and len(self.ids) > 0
        self._pred_list = None  # (``pred_list``, made when asked)
        # The predecessor's index among the followers (-1: it is not one).
        inverse = np.full(len(self.ids) + 1, -1, dtype=int)
        inverse[self.f_rows] = np.arange(n)
        self.pred_follower = np.where(self.p_rows >= 0, inverse[self.p_rows], -1)
        self.chained = self.pred_follower >= 0
        # Followers between a follower and its convoy's leader, at most (the chain's depth).
        depth, link = 0, np.where(self.chained, self.pred_follower, -1)
        while (link >= 0).any() and depth < n:
            depth += 1
            link = np.where(link >= 0, self.pred_follower[np.maximum(link, 0)], -1)
        self.chain_depth = depth
        # Heterogeneous convoys: every follower and predecessor has its own vType's physics.
        self.follower_params = train.TrainArrays(*(cols[k] for k in train.TrainArrays._fields))
        self.pred_length_m = cols["pred_length"]
        self.pred_emergency_brake = cols["pred_eb"]
        self.vc.followers_changed(cols)
        self.membership_version += 1

    @property
    def pred_list(self) -> list[str]:
        """Every follower's predecessor id, in follower order, where all are on the network
        (else empty)."""
        if self._pred_list is None:
            ids = self.ids
            self._pred_list = [ids[r] for r in self.p_rows.tolist()] if self.all_real else []
        return self._pred_list

    def rows_of_seq(self, seq: np.ndarray) -> np.ndarray:
        """Rows of the tracked vehicles with departure numbers ``seq`` (-1: not tracked)."""
        at = np.searchsorted(self._seq, seq)
        ok = (seq >= 0) & (at < len(self._seq))
        ok[ok] = self._seq[at[ok]] == seq[ok]
        return np.where(ok, at, -1)

    def train_of_id(self, vid: str) -> train.TrainParams:
        """Physics of a vehicle, also before it departed (from the route files' vType)."""
        if vid in self.train_of:
            return self.train_of[vid]
        return self.vc.scenario.train_for(self.vc.scenario.vehicles[vid].vtype)

    def drop_follower(self, f: str) -> None:
        """``f`` is no follower any more (released, or it left): its row goes."""
        self._dropped.add(f)
        pred = self.predecessor_of.get(f)
        if self.follower_of.get(pred) == f:
            del self.follower_of[pred]

    def update_membership(self) -> None:
        """Trains that arrived, departed, or were removed since the last step."""
        api = self.vc.api
        sim = api.simulation
        arrived = set(sim.getArrivedIDList())
        departed = sim.getDepartedIDList()
        if arrived or departed:
            self._change(arrived, departed)

    def remove_unknown(self) -> None:
        """Some tracked vehicle is not known to SUMO any more: removed between two steps
        (``vehicle.remove`` from the user's loop), it was in the arrived list of the step
        before, already read. (Found when reading it fails: nothing is paid for it until then;
        SUMO's vehicle count would cost an id list a step.)"""
        known = set(self.vc.api.vehicle.getIDList())
        removed = {v for v in self.ids if v not in known}
        self.removed_by_others += len(removed)
        if removed:
            self._change(removed, [])

    def _change(self, arrived: set[str], departed) -> None:
        """The rows and the follower table after ``arrived`` left and ``departed`` came."""
        t0 = time.perf_counter()
        keep = None
        if arrived:
            rows = sorted(r for r in (self.row_of.get(v) for v in arrived) if r is not None)
            for vid in arrived:
                f = self.follower_of.get(vid)
                row = self.row_of.get(vid)
                if f is None or self.predecessor_of.get(f) != vid:
                    continue
                if row is not None and row < len(self.vc.readings.position):
                    state = (
                        self.vc.readings.position[row],
                        self.vc.readings.speed[row],
                        self.vc.time_s - self.vc.dt_s,
                    )
                    self.gone[vid] = tuple(float(x) for x in state)
                self.dirty.add(f)
                # A follower runs out behind a predecessor that left where its own route ends;
                # one whose route goes on (another lap, another exit) is released: SUMO drives
                # it from here.
                if f in arrived or row is None or f not in self._follower_set:
                    continue
                j = self.followers.index(f)
                left_at = (
                    self.vc.readings.position[row] + self.vc.paths.p_offset[j]
                )  # in the follower's frame
                if self.route_info[f]["end"] - left_at > LEFT_ELSEWHERE_M:
                    self.vc.coupling.to_release.add(f)
            keep = np.ones(len(self.ids), dtype=bool)
            keep[rows] = False
            for r in reversed(rows):
                del self.ids[r]
                del self.route_ids[r]
            self._seq, self.base = self._seq[keep], self.base[keep]
            self.route_index = self.route_index[keep]
            for f in arrived & self.handed_over:
                self.drop_follower(f)
            self.handed_over -= arrived
            self.vc.authority.forget(arrived)
        n_before = len(self.ids)
        for vid in departed:
            self.on_departed(vid)
        new = self.ids[n_before:]
        if new:
            self._seq = np.concatenate(
                [self._seq, np.fromiter((self._seq_of[v] for v in new), np.int64, len(new))]
            )
            self.base = np.concatenate(
                [self.base, np.fromiter((self.base_m[v] for v in new), float, len(new))]
            )
            self.route_ids += [self.route_id_of[v] for v in new]
            self.route_index = np.concatenate(
                [self.route_index, [float(self.route_index_of[v]) for v in new]]
            )
        self.rows_version += 1
        self.rows_change = (keep, len(new))
        self.vc.readings.on_rows(keep, len(new))
        self.rebuild()
        self.membership_events += 1
        self.membership_vehicles += len(arrived) + len(new)
        self.membership_wall_s += time.perf_counter() - t0
