"""Randomised safety suite (hypothesis): the discrete formulation keeps the RBD at every step.

Each example simulates 100 convoys at once (one batch) with random leader profiles (accelerations
in [-EB, T], random stops), a random heterogeneous formation, random T2T delays in [0, tau_max],
packet loss and delay episodes longer than tau_max. 12 examples: 1,200 leader profiles.
"""

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from vc_traci.channel import CombinedDelays, DelayEpisode, DelayEpisodes, RandomDelays
from vc_traci.controller import ControllerParams
from vc_traci.standalone import PiecewiseLeader, simulate_convoys
from vc_traci.train import TrainParams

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
    followers = np.isfinite(r.min_margin_m)
    worst = int(np.argmin(np.where(followers, r.min_margin_m, np.inf)))
    assert r.collisions.sum() == 0, f"collisions {r.collisions.sum()}, worst train {worst}"
    assert r.min_margin_m[followers].min() >= -0.01, (
        f"min RBD margin {r.min_margin_m[worst]:.4f} m at train {r.train_labels[worst]} "
        f"(dt {dt}, tau_max {tau_max:.3f}, loss {loss:.3f}, long tau {long_tau:.2f}, seed {seed})"
    )
    assert np.isfinite(r.columns.get("position", np.zeros(1))).all()
