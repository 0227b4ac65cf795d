"""Focused tests that pin what the mutation check (tools/mutation_check.py) found unpinned.

Hand-computed values from the paper's equations and Table I (M = 383 t, SB = 1.5, EB = 1.8,
B = T = 2, L = 100 m, d0 = 10 m); each test names the behaviour it pins.
"""

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from analysis import metrics
from vc_traci.control import barriers, discrete_barriers, qp, train
from vc_traci.control.barriers import ClassK
from vc_traci.control.channel import DelayEpisode, DelayEpisodes, RandomDelays, T2TChannel
from vc_traci.control.controller import ControllerParams, FollowerController
from vc_traci.control.speed_limits import SpeedProfile
from vc_traci.control.stopping import StationStops, stopping_acceleration
from vc_traci.control.train import TrainArrays, TrainParams

M, SB, EB, B, T, L, D0 = 383_000.0, 1.5, 1.8, 2.0, 2.0, 100.0, 10.0
DT = 0.1
ONE = TrainArrays.stack([TrainParams()])


def davis(v):
    return (0.01176 + 0.00077616 * v + 1.6e-5 * v * v) * M


def controller(**kwargs):
    return FollowerController(ControllerParams(**kwargs), ONE, [L], [EB])


def a(x):
    return np.array([x], dtype=float)


def step(ctrl, p, v, pp, vp, ap, stale=False, **kwargs):
    return ctrl.step(a(p), a(v), a(pp), a(vp), a(ap), np.array([stale]), **kwargs)


# --- discrete formulation: worst-case predecessor from the packet age --------------------------
def test_worst_case_predecessor_hand_values():
    # 0.3 s old packet, one more step: n = 4 Euler steps at EB (dv = 0.18 m/s per step).
    p, v = discrete_barriers.worst_case_predecessor(a(100.0), a(15.0), a(0.3), a(EB), DT, 1)
    assert v[0] == pytest.approx(15.0 - 4 * 0.18)
    assert p[0] == pytest.approx(100.0 + 0.1 * (14.82 + 14.64 + 14.46 + 14.28))
    # Comes to rest after one step (0.3 -> 0.12 -> 0): no distance after standstill, no reversing.
    p, v = discrete_barriers.worst_case_predecessor(a(0.0), a(0.3), a(0.5), a(EB), DT, 0)
    assert v[0] == 0.0
    assert p[0] == pytest.approx(0.1 * 0.12)


def discrete_bounds_by_hand(p, v, pp_now, vp_now):
    """The next-step bounds, derived in docs/safety.md: v_p' = v_p - EB dt, p_p' = p_p + v_p' dt;
    b1' - m(v') = 0 at the largest v' and b2' = 0 at the largest v'."""
    vp_next = vp_now - EB * DT
    free = pp_now + vp_next * DT - p - L
    k_m = (EB - SB) * DT / (2 * SB)
    c_m = min(EB * DT**2 / 2, vp_next**2 / (2 * EB))
    # v'^2/(2 SB) + (dt + k_m) v' = free + vp'^2/(2 EB) - d0 - c_m
    c1 = free + vp_next**2 / (2 * EB) - D0 - c_m
    qa, qb = 1 / (2 * SB), DT + k_m
    v_rbd = (-qb + np.sqrt(qb * qb + 4 * qa * c1)) / (2 * qa)
    v_stand = (free - D0) / DT
    r = davis(v)
    return r + M * (v_rbd - v) / DT, r + M * (v_stand - v) / DT


@pytest.mark.parametrize("age", [0.0, 0.3])
def test_discrete_bounds_use_the_worst_case_predecessor_now(age):
    # Follower at 0 m, 10 m/s; packet: predecessor front at 200 m, 15 m/s, sent `age` ago.
    n = round(age / DT)
    vp_now = 15.0 - n * EB * DT
    pp_now = 200.0 + DT * sum(15.0 - k * EB * DT for k in range(1, n + 1))
    out = step(controller(formulation="discrete"), 0.0, 10.0, 200.0, 15.0, 0.0, True,
               dt_s=DT, age_s=a(age))  # fmt: skip
    ub_rbd, ub_stand = discrete_bounds_by_hand(0.0, 10.0, pp_now, vp_now)
    assert out.ub_rbd_n[0] == pytest.approx(ub_rbd, rel=1e-12)
    assert out.ub_standstill_n[0] == pytest.approx(ub_stand, rel=1e-12)
    # Within tau_max the reference is the nominal law (11) (here saturated at M T), not (12).
    assert out.force_ref_n[0] == pytest.approx(M * T)


def test_discrete_beyond_tau_max_uses_the_delay_aware_switch():
    # A 1 s old packet (beyond tau_max = 0.4 s) with a_{i-1} < 0: (12) service-brakes.
    out = step(controller(formulation="discrete"), 0.0, 10.0, 300.0, 15.0, -0.5, True,
               dt_s=DT, age_s=a(1.0))  # fmt: skip
    assert out.force_ref_n[0] == pytest.approx(davis(10.0) - M * SB)


def test_discrete_next_step_bounds_residuals_are_zero():
    """At the returned v', the conditions b1' - m(v', v_p') >= 0 and b2' >= 0 are tight."""
    free, vp = np.array([50.0, 12.0, 300.0]), np.array([10.0, 0.1, 25.0])
    v_rbd, v_stand = discrete_barriers.next_step_speed_bounds(free, vp, SB, EB, D0, DT)
    for v_next, name in ((v_rbd, "rbd"), (v_stand, "standstill")):
        gap_next = free - v_next * DT
        theta = v_next**2 / (2 * SB) - vp**2 / (2 * EB)
        margin = (EB - SB) * DT / (2 * SB) * v_next + np.minimum(EB * DT**2 / 2, vp**2 / (2 * EB))
        if name == "rbd":
            np.testing.assert_allclose(gap_next - theta - D0 - margin, 0.0, atol=1e-9)
        else:
            np.testing.assert_allclose(gap_next - D0, 0.0, atol=1e-9)


def test_discrete_boundary_tolerance_is_one_micrometre():
    # Standing predecessor, follower 1 nm inside the boundary: feasible at v' = 0 (rounding)...
    v_rbd, v_stand = discrete_barriers.next_step_speed_bounds(a(D0 - 1e-9), a(0.0), SB, EB, D0, DT)
    assert v_rbd[0] == 0.0 and v_stand[0] == 0.0
    # ... 1 mm inside: no next speed keeps it (infeasible).
    v_rbd, v_stand = discrete_barriers.next_step_speed_bounds(a(D0 - 1e-3), a(0.0), SB, EB, D0, DT)
    assert v_rbd[0] == -np.inf and v_stand[0] == -np.inf


def test_speed_bound_to_force_hand_values():
    got = discrete_barriers.speed_bound_to_force(np.array([9.9, -np.inf]), 10.0, davis(10.0), M, DT)
    assert got[0] == pytest.approx(davis(10.0) - M) and got[1] == -np.inf


def test_discrete_caps_braking_at_eb():
    # 11 m behind a standing predecessor at 20 m/s: the bound asks for far more than EB.
    out = step(controller(formulation="discrete"), 0.0, 20.0, 111.0, 0.0, 0.0, dt_s=DT)
    assert out.force_n[0] == pytest.approx(davis(20.0) - M * EB)


# --- QP backends: infeasible fallback, mask, cost weight --------------------------------------
F_MIN, F_MAX = a(-M * B), a(M * T)


@pytest.mark.parametrize("backend", ["exact", "osqp"])
def test_infeasible_follower_gets_full_braking(backend):
    solver = qp.make_backend(backend, 3)
    u_ref = np.array([0.5 * M, 0.5 * M, 0.1 * M])
    ub18 = np.array([-3.0 * M, np.nan, np.inf])  # infeasible, no data (NaN), free
    ub21 = np.array([np.inf, np.nan, np.inf])
    lo, hi = np.full(3, -M * B), np.full(3, M * T)
    sol = solver.solve(u_ref, lo, hi, ub18, ub21, np.full(3, M))
    np.testing.assert_array_equal(sol.feasible, [False, False, True])
    np.testing.assert_allclose(sol.force_n, [-M * B, -M * B, 0.1 * M], rtol=1e-7)


@pytest.mark.parametrize("backend", ["exact", "osqp"])
def test_bound_exactly_at_full_braking_is_feasible(backend):
    assert qp.feasible_mask(F_MIN, F_MIN, F_MAX)[0]
    sol = qp.make_backend(backend).solve(a(0.3 * M), F_MIN, F_MAX, F_MIN.copy(), F_MAX, a(M))
    assert sol.feasible[0]
    assert sol.force_n[0] == pytest.approx(-M * B, rel=1e-7)


def test_osqp_with_cost_weight_agrees_with_exact():
    u_ref, ub = np.array([0.5 * M, 0.2 * M]), np.array([0.3 * M, np.inf])
    lo, hi, m = np.full(2, -M * B), np.full(2, M * T), np.full(2, M)
    exact = qp.ExactQP().solve(u_ref, lo, hi, ub, ub, m)
    osqp_sol = qp.OsqpQP(2, cost_weight=4.0).solve(u_ref, lo, hi, ub, ub, m)
    np.testing.assert_allclose(osqp_sol.force_n, exact.force_n, rtol=1e-7)


# --- controller: speed limits, deviation (14), infeasible handling ----------------------------
FAR = 5000.0  # predecessor front far ahead: the HOCBF bounds do not bind


def test_speed_limit_cap_holds_the_limit_and_brakes_at_most_at_sb():
    ctrl = controller()
    # At the limit: the traction cap is exactly the resistance (the Euler step keeps 10 m/s).
    out = step(ctrl, 0.0, 10.0, FAR, 10.0, 0.0, speed_limit_mps=a(10.0), dt_s=DT)
    assert out.force_n[0] == pytest.approx(davis(10.0))
    # 10 m/s too fast: service braking, not harder.
    out = step(ctrl, 0.0, 20.0, FAR, 20.0, 0.0, speed_limit_mps=a(10.0), dt_s=DT)
    assert out.force_n[0] == pytest.approx(davis(20.0) - M * SB)


def test_deviation_eq14_clips_negative_theta():
    # Follower at 5 m/s, predecessor at 20 m/s, gap 50 m: theta < 0, so delta = d - d0 = 40 m.
    out = step(controller(), 0.0, 5.0, 150.0, 20.0, 0.0)
    assert out.deviation_m[0] == pytest.approx(40.0)


def test_accel_cap_caps_the_reference():
    out = step(controller(), 0.0, 10.0, FAR, 10.0, 0.0, accel_cap_mps2=a(-0.5))
    assert out.force_ref_n[0] == pytest.approx(davis(10.0) - 0.5 * M)


def test_emergency_fallback_brakes_at_eb():
    # At rest 5 m behind a standing predecessor: b1 = -5 < 0 and signed_square, so (18) fails
    # for every u (infeasible).
    out = step(controller(class_k=ClassK("signed_square"), infeasible_braking="emergency"),
               0.0, 0.0, 105.0, 0.0, 0.0)  # fmt: skip
    assert not out.feasible[0]
    assert out.force_n[0] == pytest.approx(davis(0.0) - M * EB)


def barely_infeasible(infeasible_braking):
    """Discrete formulation; the standstill bound 38.3 N below -M EB + r, the reference at M T:
    the slack-relaxed QP answers a little above the floor, full braking at it."""
    ctrl = controller(formulation="discrete", infeasible_braking=infeasible_braking)
    v, vp = 10.0, 25.0
    v_stand = v - EB * DT - 1e-5  # c2 / dt
    free = D0 + v_stand * DT
    pred_now = free + L - (vp - EB * DT) * DT
    return ctrl, step(ctrl, 0.0, v, pred_now, vp, 0.0, dt_s=DT)


def test_full_braking_is_exactly_the_floor_when_barely_infeasible():
    _, out = barely_infeasible("full")
    assert not out.feasible[0]
    assert out.force_n[0] == pytest.approx(davis(10.0) - M * EB, abs=1e-6)


def test_slack_fallback_uses_the_slack_weight():
    ctrl, out = barely_infeasible("slack")
    assert not out.feasible[0]
    lo = davis(10.0) - M * EB
    expected = qp.slack_relaxed(out.force_ref_n, a(lo), a(M * T), out.ub_rbd_n,
                                out.ub_standstill_n, 1.0, 1e4)  # fmt: skip
    assert out.force_n[0] == pytest.approx(expected[0], rel=1e-12)
    assert out.force_n[0] > lo + 50.0  # above the floor: it is the slack answer


@pytest.mark.parametrize("mode", ["full", "emergency", "slack"])
@pytest.mark.parametrize("formulation", ["paper", "discrete"])
def test_no_packet_yet_brakes_with_a_finite_force(mode, formulation):
    ctrl = controller(formulation=formulation, infeasible_braking=mode)
    out = step(ctrl, 0.0, 10.0, np.nan, np.nan, np.nan, True, dt_s=DT)
    assert not out.feasible[0]
    floor = -M * B if formulation == "paper" else davis(10.0) - M * EB
    if mode == "emergency":
        floor = davis(10.0) - M * EB
    assert out.force_n[0] == pytest.approx(floor)


# --- barriers and train ---------------------------------------------------------------------
def test_standstill_bound_linear_class_k_hand_value():
    # alpha(b) = 0.5 b: r + M (a + 0.5 (vp - v) + (vp - v) + 0.5 (vp - v + 0.5 b2))
    ub = barriers.standstill_barrier_bound(
        3.0, 10.0, 8089.5728, M, 12.0, -0.5, ClassK("linear", 0.5)
    )
    assert ub == pytest.approx(8089.5728 + M * (-0.5 + 1.0 + 0.5 * (2.0 + 1.5)))


def test_force_limits_use_b_and_t_separately():
    lo, hi = train.force_limits(TrainArrays.stack([TrainParams(max_brake=2.5, max_traction=1.2)]))
    assert lo[0] == -2.5 * M and hi[0] == pytest.approx(1.2 * M)


# --- speed limits and stops -----------------------------------------------------------------
def test_allowed_speed_accounts_for_the_step_travel():
    p = SpeedProfile(np.array([[0.0, 1000.0]]), np.array([[22.0, 16.0]]))
    got = p.allowed_speed(np.array([900.0]), np.array([1.5]), ahead_m=50.0)
    assert got[0] == pytest.approx(np.sqrt(16.0**2 + 2 * 1.5 * 50.0))


def test_stopping_law_and_dwell():
    assert stopping_acceleration(30.0, 0.0, 1.5) == pytest.approx(-1.5 + np.sqrt(90.0))
    stops = StationStops(np.array([[100.0]]), np.array([[20.0]]), np.array([1.5]))
    # Moving at 2 m/s 0.2 m short: not arrived yet; the stopping law applies.
    cap = stops.update(0.0, a(99.8), a(2.0))
    assert cap[0] == pytest.approx(-1.5 + (np.sqrt(2 * 1.5 * 0.2) - 2.0))
    assert np.isnan(stops.dwell_until[0])
    # At rest: arrives, dwells 20 s held at -SB, then no stop applies any more.
    assert stops.update(1.0, a(99.8), a(0.01))[0] == -1.5
    assert stops.dwell_until[0] == pytest.approx(21.0)
    assert stops.update(15.0, a(99.8), a(0.0))[0] == -1.5
    assert stops.update(21.0, a(99.8), a(0.0))[0] == np.inf


@settings(max_examples=300, deadline=None)
@given(
    short_m=st.floats(0.0, 5.0),
    decel=st.floats(0.3, 3.0),
    sharing=st.booleans(),
)
def test_a_follower_at_rest_short_of_its_stop_is_never_held_there(short_m, decel, sharing):
    """At rest ``short_m`` before its stop point, a follower has either arrived (its dwell
    starts) or the stopping law moves it on (cap > 0): never both not. Seen in a saturated
    flagship run: a follower held 0.53 m short by its predecessor, then asked by the law
    for -0.24 m/s^2 at rest (b = 1.5), stood for good and deadlocked the line."""
    point = 500.0
    arrive_from = np.array([[450.0]]) if sharing else None
    stops = StationStops(
        np.array([[point]]), np.array([[30.0]]), np.array([decel]), arrive_from_m=arrive_from
    )
    cap = stops.update(0.0, a(point - short_m), a(0.0))
    arrived = not np.isnan(stops.dwell_until[0])
    assert arrived or cap[0] > 0.0, (short_m, decel, cap[0])


def test_a_follower_sharing_a_platform_arrives_behind_its_predecessor():
    """``arrive_from_m``: at rest 40 m short of the stop point but with half the train on the
    platform (which starts at 0) is an arrival; at rest before that is not."""
    stops = StationStops(
        np.array([[100.0]]), np.array([[20.0]]), np.array([1.5]), arrive_from_m=np.array([[50.0]])
    )
    stops.update(0.0, a(45.0), a(0.0))
    assert np.isnan(stops.dwell_until[0])
    assert stops.update(5.0, a(60.0), a(0.0))[0] == -1.5
    assert stops.dwell_until[0] == pytest.approx(25.0)
    assert stops.update(25.0, a(60.0), a(0.0))[0] == np.inf  # its own dwell done: it leaves


# --- channel ----------------------------------------------------------------------------------
def sent_times(episodes, dt, until, n_links=1):
    ch = T2TChannel(n_links, dt, DelayEpisodes(episodes))
    out = []
    for k in range(int(round(until / dt)) + 1):
        t = k * dt
        ch.send(t, np.full(n_links, t), np.zeros(n_links), np.zeros(n_links))
        out.append((t, ch.receive(t).sent_s[0]))
    return out


def test_overlapping_episodes_take_the_larger_delay():
    eps = [DelayEpisode(0, 1.0, 0.4, 3.0), DelayEpisode(0, 1.5, 0.1, 2.5)]
    for t, sent in sent_times(eps, 0.02, 3.5):
        if 1.5 < t < 2.5:
            assert sent == pytest.approx(t - 0.4, abs=1e-9), t


def test_delay_that_is_not_a_whole_number_of_steps():
    # tau = 0.25 s at dt = 0.1 s: a packet arrives at the third step after it was sent.
    for t, sent in sent_times([DelayEpisode(0, 1.0, 0.25, 3.0)], 0.1, 3.5):
        if 1.0 - 1e-9 <= t < 1.3 - 1e-9:
            assert sent == pytest.approx(1.0), t
        elif 1.3 - 1e-9 <= t < 3.0 - 1e-9:
            assert sent == pytest.approx(t - 0.3, abs=1e-9), t
        else:
            assert sent == pytest.approx(t), t


def test_episode_on_a_link_beyond_the_channel_is_ignored():
    deliver = DelayEpisodes([DelayEpisode(5, 1.0, 0.4, 3.0)]).delivery_time(2.0, 2)
    np.testing.assert_array_equal(deliver, [2.0, 2.0])


def test_random_loss_and_delay_range():
    model = RandomDelays(0.3, loss_probability=0.2, seed=3)
    deliver = model.delivery_time(10.0, 20000)
    lost = ~np.isfinite(deliver)
    assert lost.mean() == pytest.approx(0.2, abs=0.02)
    delay = deliver[~lost] - 10.0
    assert delay.min() >= 0.0 and delay.max() <= 0.3 and delay.max() > 0.29


# --- metrics ----------------------------------------------------------------------------------
def test_rate_and_headways_do_not_depend_on_row_order():
    assert metrics.rate_per_h([3600.0, 0.0, 1800.0]) == pytest.approx(2.0)
    passes = pd.DataFrame(
        [("A", "t3", 180.0), ("A", "t1", 0.0), ("A", "t2", 60.0)],
        columns=["station", "train", "time"],
    )
    hw = metrics.headway_table(passes)
    assert hw.to_dict("records") == [
        {"station": "A", "train": "t2", "predecessor": "t1", "headway_s": 60.0, "kind": "between"},
        {"station": "A", "train": "t3", "predecessor": "t2", "headway_s": 120.0, "kind": "between"},
    ]


def test_packet_of_t_prime_is_held_on_every_link():
    """(9) on [t', t' + tau): the packet of t' itself, also for an episode that starts after
    another link's episode (the packet sent at t' is not delayed)."""
    eps = [DelayEpisode(0, 0.5, 0.1, 0.8), DelayEpisode(1, 1.0, 0.4, 1.6)]
    ch = T2TChannel(2, 0.02, DelayEpisodes(eps))
    for k in range(101):
        t = k * 0.02
        ch.send(t, np.full(2, t), np.zeros(2), np.zeros(2))
        rx = ch.receive(t)
        if 1.0 - 1e-9 <= t < 1.4 - 1e-9:
            assert rx.sent_s[1] == pytest.approx(1.0, abs=1e-9), t
            assert bool(rx.stale[1]) == (t > 1.0 + 1e-9), t


def test_cleared_episode_leaves_the_other_ones_delay():
    """Episode A (tau 0.4) clears at t'' = 2 s while B (tau 0.1) goes on: from 2 s the link
    lags by B's 0.1 s (A's packets are due at min(s + tau, t''), not at s + tau)."""
    eps = [DelayEpisode(0, 1.0, 0.4, 2.0), DelayEpisode(0, 1.5, 0.1, 3.0)]
    for t, sent in sent_times(eps, 0.02, 3.5):
        if 2.0 - 1e-9 <= t < 3.0 - 1e-9:
            assert sent == pytest.approx(t - 0.1, abs=1e-9), t


def test_every_mutant_of_the_mutation_check_still_applies():
    """tools/mutation_check.py mutates code by exact snippets: a refactor that rewrites one
    leaves a mutant that can no longer be applied (three had, unnoticed)."""
    import sys
    from pathlib import Path

    tools = str(Path(__file__).resolve().parents[1] / "tools")
    sys.path.insert(0, tools)
    try:
        import mutation_check
    finally:
        sys.path.remove(tools)
    assert mutation_check.check_snippets(mutation_check.MUTANTS) == []
