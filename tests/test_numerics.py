"""Non-finite data never becomes a force: NaN packets are lost, NaN states brake, and an OSQP
failure degrades only the followers it concerns (issue 8)."""

import numpy as np
import pytest

from vc_traci.control import qp, train
from vc_traci.control.channel import T2TChannel
from vc_traci.control.controller import ControllerParams, FollowerController
from vc_traci.control.follower_step import FollowerStep
from vc_traci.control.train import TrainParams

DT = 0.1


def _step(formulation="discrete", n=3):
    fol = train.TrainArrays.stack([TrainParams()] * n)
    ctrl = FollowerController(
        ControllerParams(formulation=formulation), fol, np.full(n, 100.0), np.full(n, 1.8)
    )
    return FollowerStep(ctrl, T2TChannel(n, DT))


@pytest.mark.parametrize("formulation", ["paper", "discrete"])
def test_nan_and_inf_packets_give_finite_forces(formulation):
    fs = _step(formulation)
    pos, v = np.array([0.0, 0.0, 0.0]), np.array([10.0, 10.0, 10.0])
    pred = np.full(3, 116.5)  # 16.5 m gaps at 10 m/s: 0.9 m above the safe gap
    fs.step(0.0, pos, v, pred, np.full(3, 10.0), np.zeros(3))
    # A NaN acceleration, an inf speed, a NaN position: all lost packets.
    res = fs.step(
        DT,
        pos + 1.0,
        v,
        pred + 1.0,
        np.array([10.0, np.inf, 10.0]),
        np.array([np.nan, 0.0, 0.0]),
    )
    assert np.isfinite(res.out.force_n).all()
    assert np.isfinite(res.speed_next_mps).all()
    assert res.rx.stale[:2].all() and not res.rx.stale[2]
    # An inf speed must not give full traction: the follower holds the last packet instead.
    assert res.out.force_n[1] == res.out.force_n[0]
    assert res.out.force_n[1] < 0.5 * fs.controller.force_max_n[1]


def test_never_received_data_brakes_and_counts_infeasible():
    fs = _step("discrete")
    res = fs.step(0.0, np.zeros(3), np.full(3, 5.0), np.full(3, np.nan), np.zeros(3), np.zeros(3))
    assert np.isfinite(res.out.force_n).all()
    assert not res.out.feasible.any()
    assert (res.accel_mps2 < 0).all()


def test_nan_own_state_is_not_commanded():
    fs = _step("discrete")
    res = fs.step(
        0.0,
        np.array([0.0, np.nan, 0.0]),
        np.array([5.0, 5.0, np.nan]),
        np.full(3, 300.0),
        np.full(3, 5.0),
        np.zeros(3),
    )
    assert np.isfinite(res.out.force_n).all()
    assert list(res.out.feasible) == [True, False, False]
    assert np.isnan(res.speed_next_mps[2])  # the plugin sends no setSpeed for it


def test_osqp_failure_degrades_only_the_followers_it_concerns():
    rng = np.random.default_rng(3)
    n = 40
    mass = np.full(n, 383000.0)
    fmin, fmax = -2 * mass, 2 * mass
    ref = rng.uniform(-2, 2, n) * mass
    ub1, ub2 = rng.uniform(-1, 3, n) * mass, rng.uniform(-1, 3, n) * mass
    exact = qp.ExactQP().solve(ref, fmin, fmax, ub1, ub2, mass)
    assert exact.feasible.all()
    backend = qp.OsqpQP(n, max_iter=1)  # the solver stops at its iteration limit
    sol = backend.solve(ref, fmin, fmax, ub1, ub2, mass)
    assert backend.failed_solves == 1
    assert 0 < backend.failed_followers < n  # some followers, not all, brake
    assert sol.feasible.sum() == n - backend.failed_followers
    upper = np.minimum(np.minimum(fmax, ub1), ub2)
    # Every force respects (3), (18) and (21), failed or not.
    assert (sol.force_n >= fmin).all() and (sol.force_n <= upper).all()
    np.testing.assert_array_equal(sol.force_n[~sol.feasible], fmin[~sol.feasible])


def test_follower_step_hands_the_packet_age_to_the_controller():
    """During a delay the controller sees the packet's age (the worst-case predecessor), not 0."""
    from vc_traci.control.channel import DelayEpisode, DelayEpisodes

    fol = train.TrainArrays.stack([TrainParams()])
    params = ControllerParams(formulation="discrete")
    ctrl = FollowerController(params, fol, np.full(1, 100.0), np.full(1, 1.8))
    fs = FollowerStep(ctrl, T2TChannel(1, DT, DelayEpisodes([DelayEpisode(0, 0.5, 0.3, 5.0)])))
    res = None
    for k in range(12):  # 1.1 s: the held packet is 0.3 s old
        t = k * DT
        res = fs.step(t, np.zeros(1), np.full(1, 15.0), np.full(1, 125.0), np.full(1, 15.0), [0.0])
    age = 1.1 - res.rx.sent_s
    assert age[0] == pytest.approx(0.3)
    ref = FollowerController(params, fol, np.full(1, 100.0), np.full(1, 1.8))
    args = (np.zeros(1), np.full(1, 15.0), res.rx.position_m, res.rx.speed_mps)
    rest = (res.rx.accel_mps2, res.rx.stale)
    with_age = ref.step(*args, *rest, dt_s=DT, age_s=age)
    without = ref.step(*args, *rest, dt_s=DT, age_s=np.zeros(1))
    assert res.out.force_n[0] == with_age.force_n[0]
    assert with_age.force_n[0] != without.force_n[0]


def test_ride_record_counts_braking_beyond_sb_and_jerk():
    from vc_traci.control.follower_step import RideRecord

    ride = RideRecord()
    ride.resize(np.arange(0), 2)
    sb = np.array([1.5, 1.2])
    ride.update(np.array([-1.5, -1.2]), sb, 0.1)  # exactly SB: not beyond
    assert ride.eb_steps == 0 and ride.max_decel_mps2 == pytest.approx(1.5)
    ride.update(np.array([-1.6, 0.3]), sb, 0.1)  # 0.1 beyond SB on the first
    assert ride.eb_steps == 1
    assert ride.max_decel_mps2 == pytest.approx(1.6)
    assert ride.max_jerk_mps3 == pytest.approx(15.0)  # (0.3 - -1.2) / 0.1
    ride.resize(np.array([1]), 1)  # the first follower left, a new one came
    ride.update(np.array([0.3, -1.0]), np.array([1.2, 1.5]), 0.1)
    assert ride.max_jerk_mps3 == pytest.approx(15.0)  # the new follower has no previous step


def test_discrete_reference_never_asks_beyond_service_braking():
    """0.5 m above the safe gap behind a slower predecessor braking at EB: (11) asks
    -3.6 m/s^2; the reference of the discrete formulation stops at -SB, and the barrier does not
    need more (it still may brake to EB when safety needs it)."""
    fol = train.TrainArrays.stack([TrainParams()])
    ctrl = FollowerController(
        ControllerParams(formulation="discrete"), fol, np.full(1, 100.0), np.full(1, 1.8)
    )
    v = np.full(1, 20.0)
    r = train.resistance(v, fol)
    # gap 81.33 m; theta = 20^2/3 - 15^2/3.6 = 70.83 m, so the deviation (14) is 0.5 m.
    pred = np.full(1, 100.0 + 81.3333333)
    args = (np.zeros(1), v, pred, np.full(1, 15.0), np.full(1, -1.8), np.zeros(1, bool))
    out = ctrl.step(*args, dt_s=DT, age_s=np.zeros(1))
    assert out.deviation_m[0] == pytest.approx(0.5, abs=1e-3)
    assert out.force_ref_n[0] == pytest.approx(r[0] - fol.mass_kg[0] * 1.5)
    assert out.feasible[0] and out.force_n[0] == out.force_ref_n[0]
