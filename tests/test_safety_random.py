"""Randomised safety suite (hypothesis): the discrete formulation keeps the RBD at every step.

Each example simulates 100 convoys at once (one batch) with random leader profiles (accelerations
in [-EB, T], random stops), a random heterogeneous formation, random T2T delays in [0, tau_max],
packet loss and delay episodes longer than tau_max. 12 examples: 1,200 leader profiles.
"""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from vc_traci.control.channel import CombinedDelays, DelayEpisode, DelayEpisodes, RandomDelays
from vc_traci.control.controller import ControllerParams
from vc_traci.control.train import TrainParams
from vc_traci.standalone import PiecewiseLeader, simulate_convoys

CONVOYS = 100


@st.composite
def formations(draw):
    trains = []
    eb_prev = None
    for i in range(3):
        sb = draw(st.floats(1.0, 1.5) if i == 0 else st.floats(0.8, min(1.5, eb_prev - 0.05)))
        eb = draw(st.floats(max(sb + 0.05, 1.4), 2.0))
        trains.append(
            TrainParams(
                mass_kg=draw(st.floats(2e5, 5e5)),
                length_m=draw(st.floats(60.0, 140.0)),
                service_brake=sb,
                emergency_brake=eb,
                max_brake=draw(st.floats(eb, 2.5)),
                max_traction=draw(st.floats(1.0, 2.0)),
            )
        )
        eb_prev = eb
    return trains


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    formation=formations(),
    seed=st.integers(0, 2**31 - 1),
    dt=st.sampled_from([0.02, 0.1, 0.2]),
    tau_max=st.floats(0.0, 0.4),
    loss=st.floats(0.0, 0.2),
    long_tau=st.floats(0.5, 5.0),
)
def test_discrete_formulation_keeps_rbd_under_faults(formation, seed, dt, tau_max, loss, long_tau):
    rng = np.random.default_rng(seed)
    leader = PiecewiseLeader.random(
        rng, CONVOYS, min_accel=-formation[0].emergency_brake, max_accel=formation[0].max_traction
    )
    links = 2 * CONVOYS
    starts = rng.uniform(0, 100, size=20)
    long_episodes = [
        DelayEpisode(int(j), float(t1), long_tau, float(t1) + long_tau + 20.0)
        for j, t1 in zip(rng.choice(links, size=20, replace=False), starts, strict=True)
    ]
    delays = CombinedDelays([RandomDelays(tau_max, loss, seed=seed), DelayEpisodes(long_episodes)])
    duration = 150.0 if dt < 0.05 else 240.0
    r = simulate_convoys(
        formation,
        ControllerParams(formulation="discrete"),
        dt_s=dt,
        duration_s=duration,
        n_convoys=CONVOYS,
        leader=leader,
        delays=delays,
        record=False,
    )
    assert_safe(r, f"dt {dt}, tau_max {tau_max:.3f}, loss {loss:.3f}, long tau {long_tau:.2f}")


def assert_safe(r, context: str = "") -> None:
    """Zero collisions and true RBD margin >= -0.01 m for *every* follower; a follower whose
    margin is NaN (its state was lost) or any non-finite state fails, it is never dropped."""
    followers = r.is_follower
    assert followers.sum() > 0
    margins = r.min_margin_m[followers]
    assert np.isfinite(margins).all(), f"non-finite RBD margin for {np.isnan(margins).sum()} trains"
    assert r.all_finite, "a train's state became non-finite"
    worst = int(np.flatnonzero(followers)[np.argmin(margins)])
    assert r.collisions.sum() == 0, f"collisions {r.collisions.sum()}, worst train {worst}"
    assert margins.min() >= -0.01, (
        f"min RBD margin {r.min_margin_m[worst]:.4f} m at train {r.train_labels[worst]} ({context})"
    )


def test_the_check_fails_on_a_nan_follower(monkeypatch):
    """The suite's check can fail: a controller that returns NaN for one follower is caught
    (before, NaN followers were dropped by ``np.isfinite(min_margin)``)."""
    from vc_traci.control import controller as ctrl_module

    real_step = ctrl_module.FollowerController.step

    def broken(self, *args, **kwargs):
        out = real_step(self, *args, **kwargs)
        force = out.force_n.copy()
        force[-1] = np.nan
        return out._replace(force_n=force)

    monkeypatch.setattr(ctrl_module.FollowerController, "step", broken)
    r = simulate_convoys(
        [TrainParams()] * 3,
        ControllerParams(formulation="discrete"),
        dt_s=0.1,
        duration_s=20.0,
        n_convoys=2,
        record=False,
        compiled=False,  # the numpy step: the one patched here
    )
    with pytest.raises(AssertionError, match="non-finite"):
        assert_safe(r)


def test_the_check_fails_on_a_violated_margin():
    """... and on a real RBD violation: the paper's formulation at dt = 0.2 s."""
    r = simulate_convoys(
        [TrainParams()] * 3,
        ControllerParams(),
        dt_s=0.2,
        duration_s=200.0,
        record=False,
    )
    with pytest.raises(AssertionError, match="min RBD margin"):
        assert_safe(r)
