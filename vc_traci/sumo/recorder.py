"""Measurements of a SUMO run: trajectory samples, station stops and platform-exit passes.

Station events are detected every step for every tracked vehicle at once (numpy), from the
vehicle's route coordinate and speed, so VC followers (which have no SUMO stops) and SUMO-driven
trains are measured the same way:

- a *stop* at a station: speed below ``STOPPED_MPS`` with the front within the platform;
  arrival = first such step, departure = first step moving again;
- a *pass*: the front crossing ``PASS_BEYOND_M`` past the platform's end (linearly
  interpolated in time) -- the front-to-front point that headways are measured at.

With a :class:`~vc_traci.sumo.streams.PartialOutputs`, trajectory samples, stops and passes are
appended to the partial files during the run (parquet part files or whole CSV lines, every
FLUSH_EVERY_S of wall time or FLUSH_MAX_ROWS buffered samples; :mod:`vc_traci.sumo.streams`)
and the trajectory is not kept in memory.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..control import train
from ..outputs import SUMO_TRAJECTORY_COLUMNS, read_table
from . import kernels as rk
from .energy import EnergyMeter
from .plugin import INVALID, VirtualCouplingListener
from .routes import station_arrays, widen

# The stream classes live in .streams; re-exported here for code that imports them from here.
from .streams import (  # noqa: F401
    FLUSH_EVERY_S,
    FLUSH_MAX_ROWS,
    PASS_COLUMNS,
    STOP_COLUMNS,
    CsvStream,
    ParquetStream,
    PartialOutputs,
)

STOPPED_MPS = 0.1
PASS_BEYOND_M = 1.0
PLATFORM_TOLERANCE_M = 1.0
CREEP_M = 0.5  # a dwelling train that moves less than this has not left its stop


def _valid(values: np.ndarray) -> np.ndarray:
    """SUMO's invalid value (a vehicle in transit) as NaN: it never reaches an output."""
    return np.where(values == INVALID, np.nan, values)


class RunRecorder:
    """Collects what ``summary.json``, ``stations.csv``, ``headways.csv`` and the trajectory
    need, reading the state the listener already has (no extra SUMO calls per step).

    With ``stream`` (a :class:`PartialOutputs`) the trajectory samples are appended to disk and
    dropped from memory; stops and passes are appended too and kept (the summary needs them).
    """

    def __init__(
        self,
        listener: VirtualCouplingListener,
        every_s: float,
        stream: PartialOutputs | None = None,
    ):
        self.vc = listener
        self.every_steps = max(int(round(every_s / listener.dt_s)), 1)
        self.step_index = 0
        self.samples: list[dict] = []  # with a stream: only those not written yet
        self.stream = stream
        self._buffered_rows = 0
        self._stops_written = self._passes_written = 0
        self.stops: list[tuple] = []  # station, train, arrival, departure
        self.passes: list[tuple] = []  # station, train, time
        self.min_margin = np.inf
        self.overlaps = 0  # times a follower's true gap became negative
        self._overlapping: set[str] = set()
        self.max_overspeed = -np.inf
        self._version = -1
        self._state: dict[str, list] = {}  # vid -> [next station index, dwelling since]
        self._prev_pos = np.zeros(0)
        self._physics = None  # the vehicles' physics, for the force column of a sample
        self._flags = np.zeros(0, dtype=np.int8)
        self.energy = EnergyMeter(listener)  # traction and braking work of every train

    def _sync(self) -> None:
        vc = self.vc
        infos = [vc.route_info[v] for v in vc.ids]
        self._sid, self._start, self._end = station_arrays(infos)
        for v in vc.ids:
            self._state.setdefault(v, [0, np.nan, np.nan, np.nan])
        state = np.array([self._state[v][1:] for v in vc.ids], dtype=float).reshape(-1, 3)
        self._next = np.array([self._state[v][0] for v in vc.ids], dtype=int)
        self._gather()
        self._dwell_since, self._stop_pos, self._moving_since = state.T.copy()
        old = getattr(self, "_ids", [])
        prev = dict(zip(old, self._prev_pos.tolist(), strict=False))
        self._prev_pos = np.array(
            [prev.get(v, p) for v, p in zip(vc.ids, vc.position, strict=False)], dtype=float
        )
        self._ids = list(vc.ids)
        self._version = vc.membership_version
        self._rows_version, self._route_version = vc.rows_version, vc.route_version
        self._rerouted_seen = len(vc.rerouted)
        self._physics = None

    def _gather(self) -> None:
        """Platform of each vehicle's next station (recomputed only when one moves on)."""
        rows = np.arange(len(self._next))
        self._k = np.minimum(self._next, self._start.shape[1] - 1)
        self._valid = self._next < self._start.shape[1]
        self._start_k = np.where(self._valid, self._start[rows, self._k], np.inf)
        self._end_k = np.where(self._valid, self._end[rows, self._k], np.inf)
        self._line = self._end_k + PASS_BEYOND_M

    def _store_state(self) -> None:
        for i, v in enumerate(self._ids):
            self._state[v] = [
                int(self._next[i]),
                float(self._dwell_since[i]),
                float(self._stop_pos[i]),
                float(self._moving_since[i]),
            ]

    def _follow_rows(self) -> None:
        """Follow the listener's rows: vehicles gone and come since the last step (rows kept,
        new rows appended) and vehicles whose route changed (their station rows recomputed);
        a full :meth:`_sync` only when a change was missed."""
        vc = self.vc
        if vc.rows_version != self._rows_version:
            if vc.rows_version != self._rows_version + 1 or self._version < 0:
                self._store_state()
                self._sync()
                return
            keep, n_new = vc.rows_change
            if keep is not None:
                self._take(keep)
            if n_new:
                self._append(vc.ids[len(vc.ids) - n_new :])
            self._ids = list(vc.ids)
            self._rows_version = vc.rows_version
        if vc.route_version != self._route_version:
            fresh = vc.rerouted[self._rerouted_seen :]
            self._rerouted_seen = len(vc.rerouted)
            self._route_version = vc.route_version
            rows = sorted({vc.row_of[v] for v in fresh if v in vc.row_of})
            if rows:
                self._replace(rows)
        self._version = vc.membership_version

    def _take(self, keep: np.ndarray) -> None:
        for name in ("_sid", "_start", "_end"):
            setattr(self, name, getattr(self, name)[keep])
        for name in ("_next", "_dwell_since", "_stop_pos", "_moving_since", "_prev_pos"):
            setattr(self, name, getattr(self, name)[keep])
        if self._physics is not None:
            self._physics = self._physics.take(np.flatnonzero(keep))
        self._gather()

    def _append(self, new: list[str]) -> None:
        vc = self.vc
        sid, start, end = station_arrays([vc.route_info[v] for v in new])
        width = max(self._start.shape[1], start.shape[1])
        self._sid = np.concatenate([widen(self._sid, width, ""), widen(sid, width, "")])
        self._start = np.concatenate([widen(self._start, width), widen(start, width)])
        self._end = np.concatenate([widen(self._end, width), widen(end, width)])
        n = len(new)
        self._next = np.concatenate([self._next, np.zeros(n, dtype=int)])
        for name in ("_dwell_since", "_stop_pos", "_moving_since"):
            setattr(self, name, np.concatenate([getattr(self, name), np.full(n, np.nan)]))
        rows = np.arange(len(vc.ids) - n, len(vc.ids))
        self._prev_pos = (
            np.concatenate([self._prev_pos, vc.position[rows]])
            if len(vc.position) == len(vc.ids)
            else np.concatenate([self._prev_pos, np.full(n, np.nan)])
        )
        if self._physics is not None:
            more = train.TrainArrays.stack([vc.train_of[v] for v in new])
            self._physics = train.TrainArrays(
                *(np.concatenate([a, b]) for a, b in zip(self._physics, more, strict=True))
            )
        self._gather()

    def _replace(self, rows: list[int]) -> None:
        """Station rows of rerouted vehicles, from their new routes (their next-station index
        is kept, as a full resync keeps it)."""
        vc = self.vc
        sid, start, end = station_arrays([vc.route_info[vc.ids[r]] for r in rows])
        width = max(self._start.shape[1], start.shape[1])
        self._sid, self._start, self._end = (
            widen(self._sid, width, ""),
            widen(self._start, width),
            widen(self._end, width),
        )
        self._sid[rows] = widen(sid, width, "")
        self._start[rows] = widen(start, width)
        self._end[rows] = widen(end, width)
        self._gather()

    def update(self) -> None:
        vc = self.vc
        if self._version < 0:
            self._sync()
        elif self._version != vc.membership_version:
            self._follow_rows()
        t = vc.time_s
        if vc.control and vc.followers:
            low, any_low, high, any_high = vc.step_extremes()
            if any_low:
                low = float(low)
                self.min_margin = min(self.min_margin, low)
                if low < -vc.scenario.controller.d0_m or self._overlapping:
                    self._count_overlaps()
            if any_high:
                self.max_overspeed = max(self.max_overspeed, float(high))
        self.energy.update()
        n = len(self._ids)
        if n:
            self._stations(t, n)
        if self.step_index % self.every_steps == 0 and n:
            self._sample(t)
            self._buffered_rows += n
        self.step_index += 1
        if self.stream is not None and self.stream.due(self._buffered_rows):
            self.flush()

    def flush(self) -> None:
        """Append what is not written yet to the stream's files."""
        if self.stream is None:
            return
        stops, passes = self.stops[self._stops_written :], self.passes[self._passes_written :]
        self.stream.write(self._frame(self.samples) if self.samples else None, stops, passes)
        self._stops_written += len(stops)
        self._passes_written += len(passes)
        self.samples, self._buffered_rows = [], 0

    def _count_overlaps(self) -> None:
        """A follower's front inside its predecessor (true gap (4) < 0) is a collision, whether
        or not SUMO reports one (SUMO misses overlaps across an edge boundary)."""
        vc = self.vc
        real, gap, _ = vc.true_spacing()
        now = {vc.followers[j] for j, g in zip(real.tolist(), gap.tolist(), strict=True) if g < 0}
        self.overlaps += len(now - self._overlapping)
        self._overlapping = now

    def _stations(self, t: float, n: int) -> None:
        if rk.AVAILABLE:
            self._stations_compiled(t, n)
            return
        vc = self.vc
        k = self._k
        pos, speed = vc.position, vc.speed
        stopped = speed < STOPPED_MPS
        dwelling = ~np.isnan(self._dwell_since)
        if stopped.any() or dwelling.any():
            at_platform = (pos >= self._start_k - PLATFORM_TOLERANCE_M) & (
                pos <= self._end_k + PLATFORM_TOLERANCE_M
            )
            arrive = stopped & at_platform & ~dwelling
            # A stop ends when the train has moved off where it stood, at the time it began to
            # move: a creep of a few cm (SUMO drawing a released train up to its stop's exact
            # position) does not split one dwell into two.
            moving = dwelling & ~stopped
            self._moving_since[moving & np.isnan(self._moving_since)] = t
            self._moving_since[dwelling & stopped] = np.nan
            leave = moving & (np.abs(pos - self._stop_pos) > CREEP_M)
            for i in np.flatnonzero(leave):
                self.stops.append(
                    (
                        self._sid[i, k[i]],
                        self._ids[i],
                        float(self._dwell_since[i]),
                        float(self._moving_since[i]),
                    )
                )
            self._dwell_since[leave] = self._moving_since[leave] = np.nan
            self._dwell_since[arrive] = t
            self._stop_pos[arrive] = pos[arrive]
        line = self._line
        beyond = pos > line
        if beyond.any():
            passed = beyond & (self._prev_pos <= line)
            for i in np.flatnonzero(passed):
                dx = pos[i] - self._prev_pos[i]
                frac = (line[i] - self._prev_pos[i]) / dx if dx > 0 else 1.0
                self.passes.append((self._sid[i, k[i]], self._ids[i], t - vc.dt_s * (1.0 - frac)))
            self._end_dwells_beyond(beyond, t)
            # A vehicle inserted beyond a station moves on without a pass.
            self._next = self._next + beyond
            self._gather()
        self._prev_pos = pos

    def _end_dwells_beyond(self, beyond: np.ndarray, t: float) -> None:
        """A train still dwelling once its front is beyond the platform has reversed where it
        stood (its front and rear swap: a platform turnback; SUMO reverses a train once its
        stop is over): its dwell ends now, or when it began to move."""
        for i in np.flatnonzero(beyond & ~np.isnan(self._dwell_since)).tolist():
            moved = self._moving_since[i]
            self.stops.append(
                (
                    self._sid[i, self._k[i]],
                    self._ids[i],
                    float(self._dwell_since[i]),
                    float(moved if moved == moved else t),
                )
            )
            self._dwell_since[i] = self._moving_since[i] = np.nan

    def _stations_compiled(self, t: float, n: int) -> None:
        """:meth:`_stations` through :func:`vc_traci.sumo.kernels.station_step`."""
        vc = self.vc
        if len(self._flags) != n:
            self._flags = np.zeros(n, dtype=np.int8)
            self._times = np.empty((3, n))
        times = self._times
        flagged = rk.station_step(
            t,
            vc.dt_s,
            vc.position,
            vc.speed,
            self._prev_pos,
            self._start_k,
            self._end_k,
            self._line,
            self._dwell_since,
            self._stop_pos,
            self._moving_since,
            STOPPED_MPS,
            PLATFORM_TOLERANCE_M,
            CREEP_M,
            self._flags,
            times[0],
            times[1],
            times[2],
        )
        if not flagged:
            return
        flags, k = self._flags, self._k
        for i in np.flatnonzero(flags & rk.LEAVE).tolist():
            self.stops.append(
                (self._sid[i, k[i]], self._ids[i], float(times[0, i]), float(times[1, i]))
            )
        for i in np.flatnonzero(flags & rk.PASS).tolist():
            self.passes.append((self._sid[i, k[i]], self._ids[i], float(times[2, i])))
        beyond = (flags & rk.BEYOND) != 0
        if beyond.any():
            self._end_dwells_beyond(beyond, t)
            self._next = self._next + beyond
            self._gather()

    def _sample(self, t: float) -> None:
        vc = self.vc
        n = len(self._ids)
        nan = np.full(n, np.nan)
        if self._physics is None:
            self._physics = train.TrainArrays.stack([vc.train_of[v] for v in self._ids])
        accel = vc.accel  # read for every vehicle only here, at a sample
        force = self._physics.mass_kg * accel + train.resistance(vc.speed, self._physics)
        sample = {
            "time": np.full(n, t),
            "train": list(self._ids),
            "position": vc.position.copy(),
            "speed": vc.speed.copy(),
            "acceleration": accel,
            "force": force,
            "force_ref": nan.copy(),
            "gap": nan.copy(),
            "safe_gap": nan.copy(),
            "pred_position_rx": nan.copy(),
            "pred_speed_rx": nan.copy(),
            "pred_accel_rx": nan.copy(),
            "delayed": np.zeros(n, bool),
            "feasible": np.ones(n, bool),
            "edge": vc.io.roads(),
            "lane_pos": _valid(vc.io.lane_positions()),
        }
        out = vc.last_output
        if out is not None and vc.followers:
            f = vc.f_rows
            # The force row is the commanded one for followers (its effect shows next step).
            sample["force"][f] = out.force_n
            sample["force_ref"][f] = out.force_ref_n
            sample["feasible"][f] = out.feasible
            rx = vc.last_rx
            sample["pred_position_rx"][f] = rx.position_m
            sample["pred_speed_rx"][f] = rx.speed_mps
            sample["pred_accel_rx"][f] = rx.accel_mps2
            sample["delayed"][f] = rx.stale
            real, gap, safe = vc.true_spacing()
            sample["gap"][f[real]] = gap
            sample["safe_gap"][f[real]] = safe
        self.samples.append(sample)

    def finish(self) -> None:
        """Close stops still open (trains dwelling when the run ends are left out); write what
        the stream has not written yet."""
        if self._version >= 0:
            self._store_state()
        self.flush()

    @staticmethod
    def _frame(samples: list[dict]) -> pd.DataFrame:
        if not samples:
            return pd.DataFrame(columns=SUMO_TRAJECTORY_COLUMNS)
        data = {
            col: np.concatenate(
                [
                    np.asarray(s[col], dtype=object if col in ("train", "edge") else None)
                    for s in samples
                ]
            )
            for col in SUMO_TRAJECTORY_COLUMNS
        }
        return pd.DataFrame(data, columns=SUMO_TRAJECTORY_COLUMNS)

    def trajectory(self) -> pd.DataFrame:
        """The trajectory samples; when streamed, read back from the files they went to (the
        final trajectory once the run has finished, else the partial one)."""
        if self.stream is None:
            return self._frame(self.samples)
        return read_table(self.stream.out_dir, "trajectory")

    def stop_events(self) -> pd.DataFrame:
        return pd.DataFrame(self.stops, columns=STOP_COLUMNS)

    def pass_events(self) -> pd.DataFrame:
        return pd.DataFrame(self.passes, columns=PASS_COLUMNS)
