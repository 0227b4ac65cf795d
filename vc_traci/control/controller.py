"""One batched control step of every VC follower: received data -> force u (Algorithm, lines 4-7).

Pure numpy, no SUMO: the standalone simulator and the SUMO plugin call the same
:meth:`FollowerController.step`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import NamedTuple

import numpy as np

from ..errors import ConfigError
from . import barriers, discrete_barriers, qp, reference, spacing, train
from .barriers import ClassK

INFEASIBLE_BRAKING = ("full", "emergency", "slack")
FORMULATIONS = ("paper", "discrete")


# Sane ranges (SI): a standstill margin of km or a convergence time of microseconds is a typo.
PLAUSIBLE = {"d0_m": (1e-3, 1000.0), "eps_c_s": (1e-2, 1e4), "tau_max_s": (1e-4, 1e4)}


@dataclass(frozen=True)
class ControllerParams:
    """Controller parameters (paper, Section IV defaults).

    d0_m: standstill margin d0 [m]; eps_c_s: convergence time eps_c [s]; cost_weight: H in (22);
    class_k: alpha in (17)/(19); backend: ``exact`` or ``osqp``; infeasible_braking: what an
    infeasible follower applies, ``full`` (-M B, the mechanical limit (3)) or ``emergency``
    (deceleration EB_i, u = max(-M B, r - M EB_i)): the rate its own follower's RBD (6) assumes,
    or ``slack`` (the slack-relaxed QP of the paper's Remark, slack weight rho = slack_weight H,
    :func:`vc_traci.control.qp.slack_relaxed`).
    """

    d0_m: float = 10.0
    eps_c_s: float = 5.0
    cost_weight: float = 1.0
    class_k: ClassK = field(default_factory=ClassK)
    backend: str = "exact"
    infeasible_braking: str = "full"
    slack_weight: float = 1e4
    formulation: str = "paper"
    tau_max_s: float = 0.4

    def __post_init__(self) -> None:
        for name in ("d0_m", "eps_c_s", "cost_weight", "tau_max_s", "slack_weight"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ConfigError(name, f"must be a number, got {value!r}")
            if not (math.isfinite(value) and value > 0):
                raise ConfigError(name, f"must be a finite number > 0, got {value!r}")
        for name, (lo, hi) in PLAUSIBLE.items():
            value = getattr(self, name)
            if not lo <= value <= hi:
                raise ConfigError(name, f"{value!r} is outside {lo:g}..{hi:g}")
        if self.formulation not in FORMULATIONS:
            raise ConfigError(
                "formulation", f"must be one of {FORMULATIONS}, got {self.formulation!r}"
            )
        if self.infeasible_braking not in INFEASIBLE_BRAKING:
            raise ConfigError(
                "infeasible_braking",
                f"must be one of {INFEASIBLE_BRAKING}, got {self.infeasible_braking!r}",
            )
        if self.backend not in qp.BACKENDS:
            raise ConfigError("backend", f"must be one of {qp.BACKENDS}, got {self.backend!r}")

    @classmethod
    def from_mapping(
        cls, data: dict, source: str | None = None, prefix: str = ""
    ) -> ControllerParams:
        data = dict(data)
        known = {f.name for f in fields(cls)} | {"class_k_gain"}
        for key in data:
            if key not in known:
                raise ConfigError(
                    f"{prefix}{key}",
                    f"unknown controller parameter (known: {sorted(known)})",
                    source,
                )
        try:
            kind = data.pop("class_k", "square")
            gain = data.pop("class_k_gain", 1.0)
            return cls(class_k=ClassK(kind, gain), **data)
        except ConfigError as err:
            raise ConfigError(f"{prefix}{err.field}", err.problem, source) from None

    def as_mapping(self) -> dict:
        """The ``[controller]`` TOML table that :meth:`from_mapping` reads back."""
        table = {f.name: getattr(self, f.name) for f in fields(self) if f.name != "class_k"}
        table["class_k"] = self.class_k.kind
        table["class_k_gain"] = self.class_k.gain
        return table


class ControlOutput(NamedTuple):
    """Per follower: the force to apply and what led to it (all [N] unless noted)."""

    force_n: np.ndarray
    force_ref_n: np.ndarray
    feasible: np.ndarray
    ub_rbd_n: np.ndarray  # bound from (18)
    ub_standstill_n: np.ndarray  # bound from (21)
    resistance_n: np.ndarray  # Davis resistance (2) at the follower's speed
    deviation_m: np.ndarray  # received-data spacing deviation delta_hat (14) [m]


class FollowerController:
    """The HOCBF follower controller for a batch of followers.

    ``followers`` holds each follower's parameters; ``pred_length_m`` and ``pred_emergency_brake``
    the predecessor's L_{i-1} and EB_{i-1} (known to the follower from the convoy's formation).
    """

    def __init__(
        self,
        params: ControllerParams,
        followers: train.TrainArrays,
        pred_length_m,
        pred_emergency_brake,
    ):
        self.params = params
        self.backend = qp.make_backend(params.backend, len(followers), params.cost_weight)
        self.set_followers(followers, pred_length_m, pred_emergency_brake)

    def set_followers(
        self, followers: train.TrainArrays, pred_length_m, pred_emergency_brake
    ) -> None:
        self.version = getattr(self, "version", 0) + 1  # the batch changed
        self.followers = followers
        self.pred_length_m = np.asarray(pred_length_m, dtype=float)
        self.pred_emergency_brake = np.asarray(pred_emergency_brake, dtype=float)
        self.force_min_n, self.force_max_n = train.force_limits(followers)

    def step(
        self,
        position_m,
        speed_mps,
        pred_position_m,
        pred_speed_mps,
        pred_accel_mps2,
        stale,
        speed_limit_mps=None,
        dt_s: float | None = None,
        accel_cap_mps2=None,
        age_s=None,
    ) -> ControlOutput:
        """Compute u for every follower from its own state and the predecessor data it received.

        Reference (11)-(13) from the received data, HOCBF bounds (18) and (21) with the
        delay-aware distance d_hat = p_hat_{i-1} - p_i - L_{i-1}, then the QP (22).

        ``speed_limit_mps`` (with the step ``dt_s``), where given, tightens the traction limit of
        (3) for this step so that the Euler step ends at or below the limit: u <= r + M (v_lim - v)
        / dt, but never asking for more than service braking (u >= r - M SB): a train entering a
        lower limit too fast brakes at SB like an overspeed supervision would, not harder, because
        its own follower's RBD assumes it brakes at most at EB. A speed limit alone never makes the
        QP infeasible.

        ``accel_cap_mps2``, where given, caps the reference acceleration (for example a stopping
        law to a station's stop point); the HOCBF filter applies unchanged.

        With ``formulation = "discrete"`` the bounds come from
        :mod:`vc_traci.control.discrete_barriers` instead of (18)/(21); they need ``dt_s`` and the
        age of the received packet ``age_s`` (default 0), and braking is capped at EB_i.
        """
        p = self.params
        f = self.followers
        r = train.resistance(speed_mps, f)
        discrete = p.formulation == "discrete"
        force_min = self.force_min_n
        rx_position_m, rx_speed_mps = pred_position_m, pred_speed_mps
        if discrete:
            if dt_s is None:
                raise ValueError("the discrete formulation needs the step length dt_s")
            force_min = np.maximum(force_min, r - f.mass_kg * f.emergency_brake)
            # Reference from the worst the predecessor can have done since its packet; the
            # delay-aware switch (12) only beyond tau_max (a longer delay than designed for).
            age = np.zeros_like(speed_mps) if age_s is None else np.asarray(age_s, dtype=float)
            if age.any():
                pred_position_m, pred_speed_mps = discrete_barriers.worst_case_predecessor(
                    rx_position_m, rx_speed_mps, age, self.pred_emergency_brake, dt_s, 0
                )
                stale = age > p.tau_max_s + 0.5 * dt_s
            else:  # fresh packets (the common case): the worst state now is the received one
                stale = np.zeros(len(age), dtype=bool)
        force_max = self.force_max_n
        if speed_limit_mps is not None:
            cap = r + f.mass_kg * (speed_limit_mps - speed_mps) / dt_s
            floor = np.maximum(force_min, r - f.mass_kg * f.service_brake)
            force_max = np.minimum(np.maximum(cap, floor), self.force_max_n)
        gap_rx = spacing.gap(pred_position_m, position_m, self.pred_length_m)
        theta_rx = spacing.braking_difference(
            speed_mps, pred_speed_mps, f.service_brake, self.pred_emergency_brake
        )
        b1 = barriers.barrier_b1(gap_rx, theta_rx, p.d0_m)
        b2 = barriers.barrier_b2(gap_rx, p.d0_m)
        deviation = np.minimum(b1, b2)  # delta = d - max(theta, 0) - d0 = min(b1, b2)  (14)
        a_nominal = reference.reference_acceleration(
            deviation, pred_speed_mps, speed_mps, pred_accel_mps2, p.eps_c_s
        )
        a_ref = reference.delay_aware_acceleration(
            a_nominal, stale, pred_accel_mps2, f.service_brake
        )
        if accel_cap_mps2 is not None:
            a_ref = np.minimum(a_ref, accel_cap_mps2)
        if discrete:
            # Nominal service brakes at most at SB: (11) passes the predecessor's acceleration
            # straight through, and a predecessor's jerky braking would otherwise reach EB down
            # the convoy. The barrier bounds below still brake up to EB when safety needs it.
            a_ref = np.maximum(a_ref, -f.service_brake)
        force_ref = reference.reference_force(a_ref, r, f.mass_kg, force_min, force_max)
        if discrete:
            ub_rbd, ub_standstill = self._discrete_bounds(
                position_m, speed_mps, pred_position_m, pred_speed_mps, r, dt_s
            )
        else:
            ub_rbd, _, _ = barriers.rbd_barrier_bound(
                b1,
                speed_mps,
                r,
                f.mass_kg,
                f.service_brake,
                pred_speed_mps,
                pred_accel_mps2,
                self.pred_emergency_brake,
                p.class_k,
            )
            ub_standstill = barriers.standstill_barrier_bound(
                b2, speed_mps, r, f.mass_kg, pred_speed_mps, pred_accel_mps2, p.class_k
            )
        sol = self.backend.solve(force_ref, force_min, force_max, ub_rbd, ub_standstill, f.mass_kg)
        force = self._infeasible_force(
            sol, force_ref, force_min, force_max, ub_rbd, ub_standstill, r
        )
        force, feasible = _finite_force(force, sol.feasible, force_min, f)
        return ControlOutput(force, force_ref, feasible, ub_rbd, ub_standstill, r, deviation)

    def _infeasible_force(self, sol, force_ref, force_min, force_max, ub_rbd, ub_standstill, r):
        """The QP's force, with infeasible followers handled as ``infeasible_braking`` says
        (the backends already give them ``force_min``: full braking)."""
        p, f = self.params, self.followers
        if sol.feasible.all() or p.infeasible_braking == "full":
            return sol.force_n
        if p.infeasible_braking == "emergency":
            fallback = np.maximum(force_min, r - f.mass_kg * f.emergency_brake)
        else:
            # No data (NaN) gives a NaN fallback, which _finite_force turns into braking.
            fallback = qp.slack_relaxed(
                force_ref,
                force_min,
                force_max,
                ub_rbd,
                ub_standstill,
                p.cost_weight,
                p.slack_weight * p.cost_weight,
            )
        return np.where(sol.feasible, sol.force_n, fallback)

    def _discrete_bounds(self, position_m, speed_mps, pred_now_m, pred_speed_now_mps, r, dt_s):
        """Upper bounds on u from the next-step conditions (discrete formulation), given the
        predecessor's worst state now; one more Euler step at EB gives its worst next state."""
        f = self.followers
        v_next = np.maximum(pred_speed_now_mps - self.pred_emergency_brake * dt_s, 0.0)
        free_gap = pred_now_m + v_next * dt_s - position_m - self.pred_length_m
        v_rbd, v_stand = discrete_barriers.next_step_speed_bounds(
            free_gap, v_next, f.service_brake, self.pred_emergency_brake, self.params.d0_m, dt_s
        )
        to_force = discrete_barriers.speed_bound_to_force
        return (
            to_force(v_rbd, speed_mps, r, f.mass_kg, dt_s),
            to_force(v_stand, speed_mps, r, f.mass_kg, dt_s),
        )


def _finite_force(force_n, feasible, force_min_n, followers: train.TrainArrays):
    """No NaN force is ever applied: where the computation gave none (a non-finite state or
    bound), the follower brakes at ``force_min`` (-M B where that is not finite either) and
    the step counts as infeasible."""
    ok = np.isfinite(force_n)
    if ok.all():
        return force_n, feasible
    full = -followers.mass_kg * followers.max_brake
    brake = np.where(np.isfinite(force_min_n), force_min_n, full)
    return np.where(ok, force_n, brake), feasible & ok
