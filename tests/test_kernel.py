"""The compiled follower step (vc_traci.control.kernel) against the numpy reference: the same
numbers to 1e-12 on random batches (heterogeneous trains, delays and loss, NaN states, speed
limits, stopping caps), for every formulation, class-K function and infeasible fallback."""

from __future__ import annotations

import numpy as np
import pytest

from vc_traci.control import kernel
from vc_traci.control.barriers import ClassK
from vc_traci.control.channel import RandomDelays, T2TChannel
from vc_traci.control.controller import ControllerParams, FollowerController
from vc_traci.control.follower_step import SB_TOLERANCE_MPS2, FollowerStep
from vc_traci.control.speed_limits import SpeedProfile
from vc_traci.control.train import TrainArrays, TrainParams

pytestmark = pytest.mark.skipif(not kernel.AVAILABLE, reason="numba not installed")

CASES = [
    dict(formulation="discrete"),
    dict(formulation="paper"),
    dict(formulation="paper", class_k=ClassK("signed_square", 0.5)),
    dict(formulation="paper", class_k=ClassK("linear", 2.0)),
    dict(formulation="discrete", infeasible_braking="emergency"),
    dict(formulation="paper", infeasible_braking="emergency", class_k=ClassK("square", 3.0)),
]


def _batch(rng, n):
    trains = [
        TrainParams(
            mass_kg=rng.uniform(2e5, 5e5),
            length_m=rng.uniform(50, 200),
            service_brake=rng.uniform(1.0, 1.4),
            emergency_brake=rng.uniform(1.5, 1.9),
            max_brake=2.0,
            max_traction=rng.uniform(1.0, 2.0),
        )
        for _ in range(n)
    ]
    return TrainArrays.stack(trains)


def _pair(params, n, seed, delays):
    rng = np.random.default_rng(seed)
    f = _batch(rng, n)
    pred = _batch(rng, n)
    steps = []
    for compiled in (False, True):
        ctrl = FollowerController(params, f, pred.length_m, pred.emergency_brake)
        model = RandomDelays(0.5, 0.2, seed=seed) if delays else None
        steps.append(FollowerStep(ctrl, T2TChannel(n, 0.1, model), compiled=compiled))
    return rng, f, steps


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(str(v) for v in c.values()))
@pytest.mark.parametrize("delays", [False, True])
def test_compiled_step_equals_numpy(case, delays):
    params = ControllerParams(**case)
    n = 37
    rng, f, (ref, fast) = _pair(params, n, 7, delays)
    assert fast.compiled and not ref.compiled
    x = rng.uniform(0, 5000, n)
    v = rng.uniform(0, 22, n)
    for k in range(300):
        t = k * 0.1
        gap = rng.uniform(-20, 400, n)
        p_pos = x + 100 + gap
        p_v = np.maximum(v + rng.normal(0, 3, n), 0)
        p_a = rng.uniform(-2, 1.5, n)
        if k % 17 == 3:  # a lost packet, an invalid state, a huge value
            p_pos[rng.integers(n)] = np.nan
            p_v[rng.integers(n)] = 1e12
            p_v[rng.integers(n)] = -0.5  # implausible: a lost packet
            p_a[rng.integers(n)] = 60.0
            x = x.copy()
            x[rng.integers(n)] = np.nan
        if k % 17 == 8:  # only a negative speed: the channel's fast path must refuse it
            p_v = p_v.copy()
            p_v[rng.integers(n)] = -0.5
        limit = rng.uniform(0, 25, n) if k % 3 else np.full(n, np.inf)
        cap = rng.uniform(-2, 2, n) if k % 5 == 1 else None
        outs = [
            s.step(t, x, v, p_pos, p_v, p_a, speed_limit_mps=limit, accel_cap_mps2=cap)
            for s in (ref, fast)
        ]
        a, b = outs
        for name in a.out._fields:
            np.testing.assert_allclose(
                getattr(b.out, name), getattr(a.out, name), rtol=1e-12, atol=0, err_msg=name
            )
        np.testing.assert_allclose(b.speed_next_mps, a.speed_next_mps, rtol=1e-12, atol=0)
        np.testing.assert_allclose(b.accel_mps2, a.accel_mps2, rtol=1e-12, atol=0)
        for name in a.rx._fields:
            np.testing.assert_array_equal(getattr(b.rx, name), getattr(a.rx, name))
        v = np.where(np.isfinite(a.speed_next_mps), a.speed_next_mps, v)
        x = np.where(np.isfinite(x), x + v * 0.1, rng.uniform(0, 5000, n))
    assert fast.infeasible_steps == ref.infeasible_steps
    np.testing.assert_allclose(fast.ride.state, ref.ride.state, rtol=1e-12, atol=0)
    assert ref.infeasible_steps > 0 and ref.ride.eb_steps > 0  # the cases were exercised


def test_compiled_speed_limits_equal_numpy():
    rng = np.random.default_rng(3)
    n, width = 23, 9
    starts = np.sort(rng.uniform(0, 8000, (n, width)), axis=1)
    starts[:, 0] = 0.0
    starts[::4, 6:] = np.inf  # padding
    limits = rng.uniform(5, 25, (n, width))
    prof = SpeedProfile(starts, limits)
    for _ in range(50):
        x = rng.uniform(-100, 9000, n)
        x[rng.integers(n)] = np.nan
        v = rng.uniform(0, 25, n)
        decel = rng.uniform(1, 1.5, n)
        vmax = rng.uniform(15, 25, n)
        auth = np.where(rng.random(n) < 0.5, rng.uniform(-10, 500, n), np.inf)
        if rng.random() < 0.3:
            auth[:] = np.inf
        ref = np.minimum(prof.allowed_speed(x, decel, v * 0.1), vmax)
        if np.isfinite(auth).any():
            ref = np.minimum(ref, np.sqrt(2.0 * decel * np.maximum(auth - v * 0.1, 0.0)))
        out, track = np.empty(n), np.empty(n)
        kernel.speed_limits(
            x, v, starts, prof._ends, prof._limits_sq, limits, decel, vmax, auth, 0.1, out, track
        )
        np.testing.assert_allclose(out, ref, rtol=1e-12, atol=0)
        np.testing.assert_array_equal(track, prof.limit_at(x))


def test_kernel_constants_are_the_references():
    from vc_traci.control import discrete_barriers

    assert kernel.SB_TOLERANCE_MPS2 == SB_TOLERANCE_MPS2
    assert kernel.BOUNDARY_TOLERANCE_M == discrete_barriers.BOUNDARY_TOLERANCE_M


def test_unsupported_controllers_run_numpy():
    f = TrainArrays.stack([TrainParams()])
    for params in (ControllerParams(backend="osqp"), ControllerParams(infeasible_braking="slack")):
        ctrl = FollowerController(params, f, [100.0], [1.8])
        assert not FollowerStep(ctrl, T2TChannel(1, 0.1)).compiled


def test_station_step_creep_and_pass_hand_values():
    """The compiled recorder loop: a dwelling train that creeps 0.3 m has not left its stop;
    one that moves 0.7 m from where it stood has, at the time it began to move; a front
    crossing the pass line is interpolated in time."""
    from vc_traci.sumo import kernels as rk

    one = lambda x: np.array([x], dtype=float)  # noqa: E731
    dwell, stop_pos, moving = one(10.0), one(100.0), one(np.nan)
    prev, flags, times = one(100.0), np.zeros(1, dtype=np.int8), np.full((3, 1), np.nan)
    args = (one(0.0), one(150.0), one(151.0), dwell, stop_pos, moving, 0.1, 1.0, 0.5, flags)

    def step(t, pos, speed):
        return rk.station_step(t, 0.1, one(pos), one(speed), prev, *args, *times)

    assert step(20.0, 100.3, 0.2) == 0 and moving[0] == 20.0  # a creep: still dwelling
    assert step(20.1, 100.7, 0.3) == 1 and flags[0] == rk.LEAVE
    assert (times[0, 0], times[1, 0]) == (10.0, 20.0) and np.isnan(dwell[0])
    prev[0] = 150.5
    assert step(30.0, 151.5, 10.0) == 1 and flags[0] == rk.PASS | rk.BEYOND
    assert times[2, 0] == pytest.approx(30.0 - 0.1 * 0.5)
