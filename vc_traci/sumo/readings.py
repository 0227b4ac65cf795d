"""Readings: the state of every tracked vehicle after SUMO's step, read by the cheapest path
(``vehicle_io``): positions along the route, speeds, and the accelerations the predecessors
send, computed from two steps' speeds where that is SUMO's own value bit for bit.
"""

from __future__ import annotations

import numpy as np

from . import kernels as rk
from . import vehicle_io
from .rail_rules import INVALID

FEW_ROWS = 16  # accel_of: up to this many vehicles, SUMO's getters cost less than the arrays
ROUTE_CHECK_STEPS = 10  # every vehicle's route read at least this often (routes_can_change off)


MOVE_TOL_M = 1e-6  # odometer off its speed by more than this: moved by someone else [m]
_NONE = np.zeros(0)


def _moved(distance, last, speed, dt_s) -> np.ndarray:
    """Which odometers moved by more than MOVE_TOL_M other than speed * dt since ``last``."""
    return np.abs(distance - last - speed * dt_s) > MOVE_TOL_M


def _in_new_rows(values: np.ndarray, keep, kept: int, n_new: int) -> np.ndarray:
    """Per-row ``values`` of the last read in the rows after a membership change (``keep``:
    the kept rows' mask, None if none left; ``n_new`` appended): NaN for the vehicles that
    came, and for all if the last read does not match the rows it had."""
    if keep is None and len(values) == kept:
        last = values
    elif keep is not None and len(values) == len(keep):
        last = values[keep]
    else:
        last = np.full(kept, np.nan)
    return np.concatenate([last, np.full(n_new, np.nan)])


class Readings:
    """What the listener knows of every tracked vehicle this step."""

    def __init__(self, vc):
        self.vc = vc
        self.position = self.speed = np.zeros(0)
        # Speeds of the last read, in the current rows, if it was one step ago (accel_of).
        self.speed_prev: np.ndarray | None = None
        self._speed_before: np.ndarray | None = None  # ... set by a membership change
        # Odometers of the last read [m], in the current rows (NaN: not read then): a vehicle
        # that moved by other than its speed was moved by someone else (``moves``).
        self.distance = np.zeros(0)
        self._distance_before: np.ndarray | None = None
        self._read_at_s = -np.inf
        self._invalid = np.zeros(0, dtype=bool)
        self._any_invalid = False
        self._reads = 0

    def on_rows(self, keep: np.ndarray | None, n_new: int) -> None:
        """The fleet's rows changed (``keep``: the kept rows' mask, None if none left; then
        ``n_new`` came): last step's speeds in the new rows, NaN for the vehicles that came,
        and for all if the last read does not match the rows it had (``accel_of``)."""
        kept = len(self.vc.fleet.ids) - n_new
        # (A second change in one step, a removal found by the read, applies to the first's.)
        self._speed_before = _in_new_rows(
            self._speed_before if self._speed_before is not None else self.speed,
            keep,
            kept,
            n_new,
        )
        self._distance_before = _in_new_rows(
            self._distance_before if self._distance_before is not None else self.distance,
            keep,
            kept,
            n_new,
        )

    def read(self) -> tuple[int, list[str], np.ndarray]:
        """Positions along the route and speeds of every tracked vehicle, this step; returns
        the routes read with them for ``Paths.note_routes``: (flags: bit 1 when a route index
        dropped, route ids, route indices)."""
        try:
            return self._read()
        except vehicle_io.VehicleGone:  # removed by someone else since the last step
            self.vc.fleet.remove_unknown()
            return self._read()

    def _read(self) -> tuple[int, list[str], np.ndarray]:
        every = self.vc.paths.routes_can_change or self._reads % ROUTE_CHECK_STEPS == 0
        self._reads += 1
        if every:
            speed, distance, route_ids, index = self.vc.io.read(self.vc.fleet.ids)
        else:
            rows, watched = self.vc.paths.watched_routes()
            speed, distance, some_ids, some_index = self.vc.io.read(self.vc.fleet.ids, watched)
            route_ids, index = self.vc.fleet.route_ids.copy(), self.vc.fleet.route_index.copy()
            for r, rid in zip(rows.tolist(), some_ids, strict=True):
                route_ids[r] = rid
            index[rows] = some_index
        # A vehicle in transit (teleporting) reports SUMO's invalid value for all of these:
        # it becomes NaN here, so it never reaches the math or an output as a number.
        before = self._speed_before if self._speed_before is not None else self.speed
        step_ago = abs(self.vc.time_s - self._read_at_s - self.vc.dt_s) < 1e-9
        last = self._distance_before if self._distance_before is not None else self.distance
        # Under SUMO's Euler update the odometer advances by exactly speed * dt (within 3e-12 m
        # on every shipped scenario): more than MOVE_TOL_M off, the vehicle was put elsewhere
        # (``moveTo``, ``moveToXY``, a teleport): bit 2.
        last = last if step_ago and len(last) == len(distance) else _NONE
        if len(speed) == len(self.vc.fleet.route_index) and rk.AVAILABLE:
            flags = rk.read_checks(
                speed,
                distance,
                index,
                self.vc.fleet.route_index,
                INVALID,
                last,
                self.vc.dt_s,
                MOVE_TOL_M,
            )
        else:
            flags = int(bool(len(speed)) and min(speed.min(), distance.min()) <= INVALID)
            flags |= 2 * bool((index < self.vc.fleet.route_index).any())
            if len(last):
                flags |= 4 * bool(_moved(distance, last, speed, self.vc.dt_s).any())
        self._any_invalid = bool(flags & 1)
        if self._any_invalid:
            invalid = (speed == INVALID) | (distance == INVALID)
            speed[invalid] = distance[invalid] = np.nan
            self._invalid = invalid
        self.speed_prev = before if step_ago and len(before) == len(speed) else None
        self._speed_before = self._distance_before = None
        self._read_at_s = self.vc.time_s
        self.speed, self.distance, self.position = speed, distance, self.vc.fleet.base + distance
        if flags & 4:
            self.vc.moves.on_moved(
                np.flatnonzero(_moved(distance, last, speed, self.vc.dt_s)), last
            )
        return flags & 3, route_ids, index

    def road(self, row: int) -> str:
        """The edge (or junction lane, ``:...``) the vehicle of ``row`` is on."""
        return self.vc.io.road(row, self.vc.fleet.ids[row])

    def lane_pos(self, row: int) -> float:
        return self.vc.io.lane_pos(row, self.vc.fleet.ids[row])

    def accel_of(self, rows: np.ndarray) -> np.ndarray:
        """SUMO's acceleration of the vehicles of ``rows`` [m/s^2] (NaN in transit)."""
        rows = np.asarray(rows, dtype=int)
        if self.vc.io.subscribes or self.speed_prev is None or len(rows) <= FEW_ROWS:
            accel = self.vc.io.accel(self._ids_of_rows(rows), rows)
        else:
            # SUMO's acceleration is (v - v_before) / dt of the step, bit for bit (its
            # SPEED2ACCEL; checked on 650,000 vehicle-steps of 5 scenarios): computed from the
            # speeds read, asked of SUMO only where last step's speed is unknown (a vehicle
            # that just came, or comes back from transit).
            accel = (self.speed[rows] - self.speed_prev[rows]) / self.vc.dt_s
            unknown = np.flatnonzero(accel != accel)
            if len(unknown):
                sub = rows[unknown]
                accel[unknown] = self.vc.io.accel([self.vc.fleet.ids[r] for r in sub.tolist()], sub)
        if self._any_invalid:  # (SUMO reports its invalid value only for a vehicle in transit)
            bad = (accel == INVALID) | self._invalid[rows]
            accel[bad] = np.nan
        return accel

    def _ids_of_rows(self, rows: np.ndarray) -> list[str]:
        return (
            self.vc.fleet.pred_list
            if rows is self.vc.fleet.p_rows
            else [self.vc.fleet.ids[r] for r in rows.tolist()]
        )

    @property
    def accel(self) -> np.ndarray:
        """Acceleration of every tracked vehicle [m/s^2] (read when asked)."""
        return self.accel_of(np.arange(len(self.vc.fleet.ids)))

    def predecessor_state(self):
        """(position, speed, accel) each follower's predecessor sends. One that has left the
        network is a virtual train running on at its last speed (see ``Fleet._follower_row``); one
        that has not departed yet, or is in transit, sends nothing (NaN: a lost packet)."""
        real = self.vc.fleet.p_rows >= 0
        if self.vc.fleet.all_real:
            r = self.vc.fleet.p_rows
            pos = (
                self.position[r] + self.vc.paths.p_offset
                if self.vc.paths.offset_any
                else self.position[r]
            )
            return pos, self.speed[r], self.accel_of(r), real
        rows = np.where(real, self.vc.fleet.p_rows, 0)
        nan = np.full(len(rows), np.nan)
        if len(self.vc.fleet.ids):
            pos = np.where(real, self.position[rows] + self.vc.paths.p_offset, nan)
            v = np.where(real, self.speed[rows], nan)
            a = np.where(real, self.accel_of(rows), nan)
        else:
            pos, v, a = nan, nan.copy(), nan.copy()
        left = self.vc.fleet.has_left & ~real
        if left.any():
            p0, v0, t0 = self.vc.fleet.gone_state[:, left]
            pos[left] = np.maximum(
                p0 + v0 * (self.vc.time_s - t0), self.vc.fleet.virtual_front[left]
            )
            v[left], a[left] = v0, 0.0
        return pos, v, a, real
