"""Property tests: the exact and OSQP backends agree, and (18)/(21) hold at the returned force."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from vc_traci.control import barriers, qp, train
from vc_traci.control.barriers import ClassK
from vc_traci.control.controller import ControllerParams, FollowerController
from vc_traci.control.train import TrainArrays, TrainParams

N = 40
PARAMS = TrainArrays.stack([TrainParams()] * N)
M = PARAMS.mass_kg
F_MIN, F_MAX = train.force_limits(PARAMS)


def arr(lo, hi):
    return hnp.arrays(np.float64, N, elements=st.floats(lo, hi, allow_nan=False))


states = st.fixed_dictionaries(
    {
        "p": arr(-50.0, 600.0),  # follower position; predecessor's rear is at 100 m + gap
        "v": arr(0.0, 30.0),
        "vp": arr(0.0, 30.0),
        "ap": arr(-1.8, 2.0),
        "stale": hnp.arrays(np.bool_, N),
        "kind": st.sampled_from(("square", "signed_square", "linear")),
    }
)


def controllers(kind):
    ck = ClassK(kind)
    return [
        FollowerController(
            ControllerParams(class_k=ck, backend=b), PARAMS, np.full(N, 100.0), np.full(N, 1.8)
        )
        for b in qp.BACKENDS
    ]


def constraint_residuals(s, u, kind):
    """(18) and (21) as 'expression >= 0' at force u, with a scale for relative checks."""
    ck = ClassK(kind)
    gap = 500.0 - s["p"] - 100.0
    r = train.resistance(s["v"], PARAMS)
    theta = s["v"] ** 2 / (2 * 1.5) - s["vp"] ** 2 / (2 * 1.8)
    b1, b2 = gap - theta - 10.0, gap - 10.0
    t18 = [
        -(s["v"] / (M * 1.5)) * u,
        (r / (M * 1.5) - 1) * s["v"],
        (s["ap"] / 1.8 + 1) * s["vp"],
        ck.alpha(b1),
    ]
    rel = s["vp"] - s["v"]
    t21 = [-u / M, r / M, s["ap"], ck.dalpha(b2) * rel, ck.alpha(rel + ck.alpha(b2))]
    return sum(t18), sum(np.abs(t) for t in t18), sum(t21), sum(np.abs(t) for t in t21)


@settings(max_examples=150, deadline=None)
@given(states)
def test_backends_agree_and_constraints_hold(s):
    pos_pred = np.full(N, 500.0)
    outs = [
        c.step(s["p"], s["v"], pos_pred, s["vp"], s["ap"], s["stale"])
        for c in controllers(s["kind"])
    ]
    exact, osqp_out = outs
    # Same infeasibility decision; infeasible followers brake fully.
    np.testing.assert_array_equal(exact.feasible, osqp_out.feasible)
    np.testing.assert_array_equal(exact.force_n[~exact.feasible], F_MIN[~exact.feasible])
    # Same force where feasible, within 1e-6 relative to the force scale M * 1 N/kg.
    f = exact.feasible
    np.testing.assert_allclose(osqp_out.force_n[f], exact.force_n[f], rtol=1e-6, atol=1e-6 * M[0])
    for out in outs:
        assert np.all(out.force_n >= F_MIN - 1e-6 * M) and np.all(out.force_n <= F_MAX + 1e-6 * M)
        c18, s18, c21, s21 = constraint_residuals(s, out.force_n, s["kind"])
        assert np.all(c18[f] >= -1e-6 * s18[f]), (c18[f].min(), s["kind"])
        assert np.all(c21[f] >= -1e-6 * s21[f]), (c21[f].min(), s["kind"])


@settings(max_examples=100, deadline=None)
@given(arr(-1e7, 1e7), arr(-1e7, 1e7), arr(-1e7, 1e7))
def test_exact_is_the_qp_minimiser(u_ref, ub18, ub21):
    u_ref = np.clip(u_ref, F_MIN, F_MAX)  # (13) saturates the reference
    sol = qp.ExactQP().solve(u_ref, F_MIN, F_MAX, ub18, ub21, M)
    feasible = np.minimum(ub18, ub21) >= F_MIN
    np.testing.assert_array_equal(sol.feasible, feasible)
    upper = np.minimum.reduce([F_MAX, ub18, ub21])
    u = sol.force_n
    # Feasible and no feasible point closer to u_ref: the projection of u_ref on [F_MIN, upper].
    assert np.all(u[feasible] <= upper[feasible]) and np.all(u[feasible] >= F_MIN[feasible])
    np.testing.assert_array_equal(u[feasible], np.clip(u_ref, F_MIN, upper)[feasible])


def test_osqp_problem_is_persistent_and_grows():
    backend = qp.OsqpQP(capacity=2)
    problem = backend._problem
    for n in (2, 2, 1):
        ones = np.ones(n)
        backend.solve(0.1 * M[:n] * ones, F_MIN[:n], F_MAX[:n], np.inf * ones, np.inf * ones, M[:n])
        assert backend._problem is problem  # updated in place, never rebuilt
    backend.solve(np.zeros(5), F_MIN[:5], F_MAX[:5], np.full(5, np.inf), np.full(5, np.inf), M[:5])
    assert backend._capacity >= 5


def test_barrier_bounds_vectorised_equal_scalar():
    rng = np.random.default_rng(1)
    v, vp, ap, b = (
        rng.uniform(0, 30, 5),
        rng.uniform(0, 30, 5),
        rng.uniform(-1, 1, 5),
        rng.uniform(0, 50, 5),
    )
    r = train.resistance(v, PARAMS.take(np.arange(5)))
    batch = barriers.standstill_barrier_bound(b, v, r, M[:5], vp, ap, ClassK())
    single = [
        barriers.standstill_barrier_bound(b[i], v[i], r[i], M[0], vp[i], ap[i], ClassK())
        for i in range(5)
    ]
    np.testing.assert_allclose(batch, single)


def test_slack_relaxed_hand_values():
    one = np.array([1.0])
    # Bounds 50 and 80, reference 100, H = rho = 1: stationary point (100 + 50) / 2 = 75.
    u = qp.slack_relaxed(100 * one, -1e3 * one, 1e3 * one, 50 * one, 80 * one, 1.0, 1.0)
    assert u[0] == pytest.approx(75.0)
    # Above both bounds: (100 + (50 + 55)) / 3.
    u = qp.slack_relaxed(100 * one, -1e3 * one, 1e3 * one, 50 * one, 55 * one, 1.0, 1.0)
    assert u[0] == pytest.approx(205.0 / 3.0)
    # Infeasible hard QP, rho >> H: full braking, as the fallback.
    u = qp.slack_relaxed(100 * one, -766e3 * one, 766e3 * one, -1e6 * one, 0 * one, 1.0, 1e4)
    assert u[0] == -766e3


@settings(max_examples=200, deadline=None)
@given(st.floats(-5, 5), st.floats(-5, 5), st.floats(-5, 5), st.floats(0.01, 100))
def test_slack_relaxed_minimises_its_objective(u_ref, ub1, ub2, rho):
    grid = np.linspace(-2.0, 2.0, 40001)
    cost = (grid - u_ref) ** 2 + rho * (
        np.maximum(grid - ub1, 0) ** 2 + np.maximum(grid - ub2, 0) ** 2
    )
    u = qp.slack_relaxed(
        np.array([u_ref]),
        np.array([-2.0]),
        np.array([2.0]),
        np.array([ub1]),
        np.array([ub2]),
        1.0,
        rho,
    )[0]
    best = grid[np.argmin(cost)]
    assert abs(u - best) <= 2e-4 + 1e-9
