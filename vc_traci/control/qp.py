"""The follower QP (22) for all followers at once, with two backends that must agree.

    min_u  H (u - u_ref)^2   s.t.  -M B <= u <= M T  (3),   u <= ub_18  (18),   u <= ub_21  (21)

Every constraint is a bound on the scalar u of one follower, so the batch is separable:

- ``exact``: the closed form u = max(-M B, min(u_ref, M T, ub_18, ub_21)) (u_ref is already
  inside the box by (13)), infeasible exactly when min(ub_18, ub_21) < -M B.
- ``osqp``: one persistent OSQP problem holding every follower (set up once, updated in place
  each step, warm-started), as a general QP solver would be used on board.

An infeasible follower gets full braking -M B (the paper leaves this open; it is the safe default)
and is reported in ``feasible``.
"""

from __future__ import annotations

import logging
from typing import NamedTuple

import numpy as np

from ..errors import ConfigError

BACKENDS = ("exact", "osqp")
_log = logging.getLogger(__name__)


class QPSolution(NamedTuple):
    force_n: np.ndarray
    feasible: np.ndarray


def feasible_mask(force_min_n, ub_rbd_n, ub_standstill_n):
    """A follower's QP (22) has a solution iff both HOCBF bounds lie above -M B."""
    return np.minimum(ub_rbd_n, ub_standstill_n) >= force_min_n


def slack_relaxed(
    force_ref_n,
    force_min_n,
    force_max_n,
    ub_rbd_n,
    ub_standstill_n,
    cost_weight: float,
    slack_weight: float,
):
    """Closed-form solution of the slack-relaxed QP (the paper's Remark after (22)):

        min_u  H (u - u_ref)^2 + rho (s1^2 + s2^2)   s.t.  -M B <= u <= M T,  u <= ub_j + s_j,
                                                            s_j >= 0,

    i.e. minimise the convex piecewise quadratic H (u - u_ref)^2 + rho sum_j max(u - ub_j, 0)^2
    over the box. With b_lo <= b_hi the two bounds, the stationary point lies in one of
    u <= b_lo: u_ref; [b_lo, b_hi]: (H u_ref + rho b_lo) / (H + rho);
    u >= b_hi: (H u_ref + rho (b_lo + b_hi)) / (H + 2 rho). Always feasible; where the hard QP
    is infeasible (b_lo < -M B) and rho >> H the answer is -M B, the same as full braking.
    """
    lo = np.minimum(ub_rbd_n, ub_standstill_n)
    hi = np.maximum(ub_rbd_n, ub_standstill_n)
    h, rho = cost_weight, slack_weight
    with np.errstate(over="ignore", invalid="ignore"):  # only on infeasible steps; inf bounds
        u = np.where(force_ref_n <= lo, force_ref_n, (h * force_ref_n + rho * lo) / (h + rho))
        u = np.where(u > hi, (h * force_ref_n + rho * (lo + hi)) / (h + 2.0 * rho), u)
    return np.minimum(np.maximum(u, force_min_n), force_max_n)


class ExactQP:
    """Closed-form solution of the separable QP (22)."""

    name = "exact"

    def solve(self, force_ref_n, force_min_n, force_max_n, ub_rbd_n, ub_standstill_n, mass_kg):
        upper = np.minimum(np.minimum(force_max_n, ub_rbd_n), ub_standstill_n)
        feasible = upper >= force_min_n
        # u_ref >= -M B by (13), so an infeasible follower (upper < -M B) gets -M B here too;
        # NaN data (no packet received yet) is infeasible and must not leak into the force.
        force = np.maximum(force_min_n, np.minimum(force_ref_n, upper))
        if not feasible.all():
            force = np.where(feasible, force, force_min_n)
        return QPSolution(force, feasible)


class OsqpQP:
    """All followers' QPs (22) as one persistent OSQP problem.

    Decision variable w = u / M [N/kg] (forces of 1e5-1e6 N make OSQP badly scaled); rows are
    the box (3), (18) and (21), each an identity block, so the matrices never change and only
    q, l, u are updated in place each step. The cost weight H scales each follower's separable
    term and does not move its minimiser; it is kept as P = 2 H.

    Infeasibility of a scalar QP with upper bounds is decided exactly by :func:`feasible_mask`;
    an infeasible follower's HOCBF rows are relaxed for that step so the other followers still
    get their solution from the shared problem, and it receives -M B.

    The problem has room for ``capacity`` followers and grows (rebuilding once) when more arrive;
    unused slots hold a trivial QP.
    """

    name = "osqp"

    def __init__(
        self,
        capacity: int = 1,
        cost_weight: float = 1.0,
        eps: float = 1e-10,
        max_iter: int = 20000,
    ):
        import osqp  # imported here: the exact backend must work without it

        self._osqp = osqp
        self._cost_weight = float(cost_weight)
        self._eps = eps
        self._max_iter = int(max_iter)
        self._capacity = 0
        self._problem = None
        self.last_iterations = 0
        self.failed_solves = 0
        self.failed_followers = 0  # follower-steps left without an admissible iterate
        self._build(max(int(capacity), 1))

    def _build(self, capacity: int) -> None:
        import scipy.sparse as sp

        n = capacity
        self._capacity = n
        self._q = np.zeros(n)
        self._l = np.concatenate([np.full(n, -1.0), np.full(2 * n, -np.inf)])
        self._u = np.concatenate([np.full(n, 1.0), np.full(2 * n, np.inf)])
        P = sp.diags(np.full(n, 2.0 * self._cost_weight)).tocsc()
        A = sp.vstack([sp.eye(n)] * 3).tocsc()
        self._problem = self._osqp.OSQP()
        self._problem.setup(
            P,
            self._q.copy(),
            A,
            self._l.copy(),
            self._u.copy(),
            verbose=False,
            eps_abs=self._eps,
            eps_rel=self._eps,
            polishing=False,
            warm_starting=True,
            max_iter=self._max_iter,
        )

    def solve(self, force_ref_n, force_min_n, force_max_n, ub_rbd_n, ub_standstill_n, mass_kg):
        n = len(force_ref_n)
        if n > self._capacity:
            self._build(max(n, 2 * self._capacity))
        cap = self._capacity
        feasible = feasible_mask(force_min_n, ub_rbd_n, ub_standstill_n)
        q, lo, u = self._q, self._l, self._u
        q[:n] = -2.0 * self._cost_weight * force_ref_n / mass_kg
        q[n:] = 0.0
        lo[:n] = force_min_n / mass_kg
        u[:n] = force_max_n / mass_kg
        lo[n:cap], u[n:cap] = -1.0, 1.0
        u[cap : cap + n] = np.where(feasible, ub_rbd_n / mass_kg, np.inf)
        u[2 * cap : 2 * cap + n] = np.where(feasible, ub_standstill_n / mass_kg, np.inf)
        u[cap + n : 2 * cap] = np.inf
        u[2 * cap + n :] = np.inf
        self._problem.update(q=q, l=lo, u=u)
        result = self._problem.solve(raise_error=False)
        self.last_iterations = result.info.iter
        x = np.asarray(result.x[:n], dtype=float) if result.x is not None else np.full(n, np.nan)
        force = x * mass_kg
        if result.info.status_val != self._osqp.SolverStatus.OSQP_SOLVED:
            # Never raise inside the control loop. The problem is separable, so a solver failure
            # (e.g. the iteration limit) only concerns the followers whose iterate violates one
            # of their own bounds (3), (18), (21): they are treated as infeasible (full
            # braking); the others keep their iterate, which satisfies all of them.
            upper = np.minimum(np.minimum(force_max_n, ub_rbd_n), ub_standstill_n)
            ok = np.isfinite(force) & (force >= force_min_n) & (force <= upper)
            self.failed_solves += 1
            self.failed_followers += int(np.count_nonzero(feasible & ~ok))
            _log.warning(
                "OSQP status %r: %d of %d followers brake fully this step",
                result.info.status,
                int(np.count_nonzero(feasible & ~ok)),
                n,
            )
            feasible = feasible & ok
        force = np.where(feasible, force, force_min_n)
        return QPSolution(force, feasible)


def make_backend(name: str, capacity: int = 1, cost_weight: float = 1.0):
    if name == "exact":
        return ExactQP()
    if name == "osqp":
        return OsqpQP(capacity, cost_weight)
    raise ConfigError("backend", f"must be one of {BACKENDS}, got {name!r}")
