"""SUMO-free convoy simulator: leaders follow a speed profile, followers run the HOCBF controller.

Any number of convoys of the same formation run side by side on independent lines, all followers
of all convoys in one batch. Integration is the semi-implicit Euler update SUMO uses
(:func:`vc_traci.control.train.euler_step`), so the SUMO plugin can be checked against this
step by step.

Order within step k (time t = k dt): every train sends its state (p, v, a) where a is its
realised acceleration over the previous step (what SUMO reports, and all a train can know of
itself before the step); followers receive through the T2T channel and compute u; every train
moves by one Euler step.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, fields

import numpy as np
import pandas as pd

from .control import spacing, train
from .control.channel import T2TChannel
from .control.controller import ControllerParams, FollowerController
from .control.follower_step import FollowerStep, RideRecord
from .errors import ConfigError
from .outputs import TRAJECTORY_COLUMNS


@dataclass(frozen=True)
class LeaderProfile:
    """Leader acceleration profile: accelerate at ``accel_mps2`` up to ``cruise_speed_mps``,
    cruise, then from ``brake_start_s`` brake at ``brake_mps2`` to standstill.

    The paper does not give its leader's profile; the default reproduces its reported shapes.
    """

    accel_mps2: float = 0.8
    cruise_speed_mps: float = 25.0
    brake_start_s: float = 102.0
    brake_mps2: float = 0.35

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ConfigError(f"leader.{f.name}", f"must be a finite number > 0, got {value!r}")

    def acceleration(self, t_s, speed_mps, dt_s: float):
        """Commanded leader acceleration at time ``t_s`` (array; t < 0: waiting at rest) [m/s^2]."""
        t_s = np.asarray(t_s, dtype=float)
        accel = np.minimum(self.accel_mps2, (self.cruise_speed_mps - speed_mps) / dt_s)
        brake = np.maximum(-self.brake_mps2, -speed_mps / dt_s)
        return np.where(t_s < 0.0, 0.0, np.where(t_s < self.brake_start_s, accel, brake))


@dataclass
class SimulationResult:
    """Arrays of shape (steps + 1, trains) for every trajectory column, plus timing."""

    columns: dict
    train_labels: list
    controller_s: float
    controller_calls: int
    n_followers: int
    infeasible_steps: np.ndarray  # per train (0 for leaders)
    min_margin_m: np.ndarray  # per train: min over steps of true gap - safe gap (inf: leader)
    collisions: np.ndarray  # per train: times its true gap went from >= 0 to < 0
    is_follower: np.ndarray  # per train
    all_finite: bool  # every state of every train stayed finite (checked with record=False too)
    ride: RideRecord  # followers' strongest deceleration, steps beyond SB, largest jerk

    @property
    def mean_step_us(self) -> float:
        """Controller time (reference (13) + barriers (18)/(21) + QP (22)) per follower per step."""
        return 1e6 * self.controller_s / max(self.controller_calls * self.n_followers, 1)

    def trajectory(self) -> pd.DataFrame:
        steps, n = self.columns["position"].shape
        data = {
            "time": np.repeat(self.columns["time"], n),
            "train": np.tile(np.array(self.train_labels, dtype=object), steps),
        }
        for name in TRAJECTORY_COLUMNS[2:]:
            data[name] = self.columns[name].reshape(-1)
        return pd.DataFrame(data, columns=TRAJECTORY_COLUMNS)


def simulate_convoys(
    formation: list[train.TrainParams],
    controller: ControllerParams,
    *,
    dt_s: float = 0.02,
    duration_s: float = 200.0,
    n_convoys: int = 1,
    leader: LeaderProfile | None = None,
    leader_start_s=None,
    delays=None,
    record: bool = True,
    start_time_s: float = 0.0,
    speed_limit_mps: float | None = None,
    compiled: bool | None = None,
) -> SimulationResult:
    """Simulate ``n_convoys`` convoys of ``formation`` (index 0 the leader), starting at rest
    with every gap equal to d0. Link j (for delays) is the j-th follower overall: convoy c,
    position i >= 1 -> link c * (len(formation) - 1) + i - 1. Step k is at time
    ``start_time_s`` + k dt (delay episodes are in that clock; the leader profile starts at
    ``start_time_s``). ``speed_limit_mps`` caps the followers' speed as a constant line
    limit does in SUMO (:meth:`vc_traci.control.controller.FollowerController.step`).
    ``compiled=False`` runs the numpy reference of the step (:class:`FollowerStep`).
    """
    if len(formation) < 2:
        raise ConfigError("trains", "a convoy needs at least 2 trains (a leader and a follower)")
    if not (dt_s > 0 and duration_s > 0):
        raise ConfigError("dt_s", "step length and duration must be > 0")
    for i in range(1, len(formation)):
        train.check_follower_pair(formation[i], formation[i - 1], f"trains[{i}].")
    leader = leader or LeaderProfile()
    n_form = len(formation)
    n = n_convoys * n_form
    trains = train.TrainArrays.stack(list(formation) * n_convoys)
    position_in_convoy = np.tile(np.arange(n_form), n_convoys)
    followers = np.flatnonzero(position_in_convoy > 0)
    leaders = np.flatnonzero(position_in_convoy == 0)
    preds = followers - 1
    fol = trains.take(followers)
    start = np.zeros(n_convoys) if leader_start_s is None else np.asarray(leader_start_s, float)

    ctrl = FollowerController(
        controller, fol, trains.length_m[preds], trains.emergency_brake[preds]
    )
    follower_step = FollowerStep(ctrl, T2TChannel(len(followers), dt_s, delays), compiled=compiled)

    # Rest, gaps d0: the last train's front at 0.
    p = np.zeros(n)
    for i in range(n_form - 2, -1, -1):
        p[position_in_convoy == i] = (
            p[position_in_convoy == i + 1] + formation[i].length_m + controller.d0_m
        )
    v = np.zeros(n)
    a_meas = np.zeros(n)
    steps = int(round(duration_s / dt_s))

    cols = {}
    if record:
        for name in TRAJECTORY_COLUMNS[2:]:
            cols[name] = np.full((steps + 1, n), np.nan)
        cols["delayed"] = np.zeros((steps + 1, n), dtype=bool)
        cols["feasible"] = np.ones((steps + 1, n), dtype=bool)
        cols["time"] = start_time_s + np.arange(steps + 1) * dt_s
    infeasible = np.zeros(n, dtype=int)
    min_margin = np.full(n, np.inf)
    collisions = np.zeros(n, dtype=int)
    finite = True
    was_overlapping = np.zeros(len(followers), dtype=bool)
    force = np.zeros(n)
    accel_cmd = np.zeros(n)
    clock = 0.0
    limit = None if speed_limit_mps is None else np.full(len(followers), float(speed_limit_mps))
    for k in range(steps + 1):
        t = start_time_s + k * dt_s
        tic = time.perf_counter()
        res = follower_step.step(
            t, p[followers], v[followers], p[preds], v[preds], a_meas[preds], limit
        )
        clock += time.perf_counter() - tic
        out, rx = res.out, res.rx
        infeasible[followers] += ~out.feasible

        accel_cmd[leaders] = leader.acceleration(t - start_time_s - start, v[leaders], dt_s)
        force[followers] = out.force_n
        force[leaders] = trains.mass_kg[leaders] * accel_cmd[leaders] + train.resistance(
            v[leaders], trains.take(leaders)
        )
        v_new = np.empty(n)
        v_new[leaders] = train.next_speed(v[leaders], accel_cmd[leaders], dt_s)  # (1)
        v_new[followers] = res.speed_next_mps
        p_new, a_real = p + v_new * dt_s, (v_new - v) / dt_s

        true_gap = spacing.gap(p[preds], p[followers], trains.length_m[preds])
        margin = true_gap - spacing.safe_gap(
            v[followers],
            v[preds],
            fol.service_brake,
            trains.emergency_brake[preds],
            controller.d0_m,
        )
        # NaN propagates into the minimum, so a follower whose state is lost fails any check.
        min_margin[followers] = np.minimum(min_margin[followers], margin)
        finite = finite and bool(np.isfinite(p_new).all() and np.isfinite(v_new).all())
        overlapping = true_gap < 0.0
        collisions[followers] += overlapping & ~was_overlapping
        was_overlapping = overlapping
        if record:
            cols["position"][k] = p
            cols["speed"][k] = v
            cols["acceleration"][k] = a_real
            cols["force"][k] = force
            cols["force_ref"][k, followers] = out.force_ref_n
            cols["gap"][k, followers] = true_gap
            cols["safe_gap"][k, followers] = true_gap - margin
            cols["pred_position_rx"][k, followers] = rx.position_m
            cols["pred_speed_rx"][k, followers] = rx.speed_mps
            cols["pred_accel_rx"][k, followers] = rx.accel_mps2
            cols["delayed"][k, followers] = rx.stale
            cols["feasible"][k, followers] = out.feasible
        if k < steps:
            p, v, a_meas = p_new, v_new, a_real

    labels = [
        str(i) if n_convoys == 1 else f"{c}.{i}" for c in range(n_convoys) for i in range(n_form)
    ]
    return SimulationResult(
        cols,
        labels,
        clock,
        steps + 1,
        len(followers),
        infeasible,
        min_margin,
        collisions,
        position_in_convoy > 0,
        finite,
        follower_step.ride,
    )


class PiecewiseLeader:
    """Leaders (one per convoy) following piecewise-constant accelerations.

    ``durations_s`` and ``accels_mps2`` have shape (convoys, segments); after the last segment
    the acceleration is 0. Speeds stay within [0, ``max_speed_mps``]: a negative segment long
    enough brings the leader to a stop, where it waits until a positive one.
    """

    def __init__(self, durations_s, accels_mps2, max_speed_mps: float = 25.0):
        self.accels = np.asarray(accels_mps2, dtype=float)
        self.ends = np.cumsum(np.asarray(durations_s, dtype=float), axis=1)
        self.max_speed_mps = float(max_speed_mps)
        self._rows = np.arange(self.accels.shape[0])
        self._padded = np.concatenate([self.accels, np.zeros((len(self._rows), 1))], axis=1)

    @classmethod
    def random(
        cls,
        rng: np.random.Generator,
        n_convoys: int,
        segments: int = 12,
        min_accel: float = -1.8,
        max_accel: float = 2.0,
        max_speed_mps: float = 25.0,
        segment_s=(2.0, 25.0),
        stop_probability: float = 0.25,
    ) -> PiecewiseLeader:
        """Random profiles: accelerations uniform in [min_accel, max_accel], random durations,
        and with ``stop_probability`` per segment a braking long enough to stop."""
        durations = rng.uniform(*segment_s, size=(n_convoys, segments))
        accels = rng.uniform(min_accel, max_accel, size=(n_convoys, segments))
        stops = rng.random((n_convoys, segments)) < stop_probability
        accels[stops] = rng.uniform(min_accel, -0.3, size=stops.sum())
        durations[stops] = np.maximum(durations[stops], max_speed_mps / -accels[stops] + 5.0)
        return cls(durations, accels, max_speed_mps)

    @property
    def duration_s(self) -> float:
        return float(self.ends[:, -1].max())

    def acceleration(self, t_s, speed_mps, dt_s: float):
        t_s = np.broadcast_to(np.asarray(t_s, dtype=float), self._rows.shape)
        seg = (self.ends <= t_s[:, None]).sum(axis=1)
        a = np.where(t_s < 0.0, 0.0, self._padded[self._rows, seg])
        a = np.minimum(a, (self.max_speed_mps - speed_mps) / dt_s)
        return np.maximum(a, -speed_mps / dt_s)
