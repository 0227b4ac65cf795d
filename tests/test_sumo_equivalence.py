"""The SUMO plugin and the standalone simulator run the same step: same trajectories, step by step.

Both call :class:`vc_traci.control.follower_step.FollowerStep`; SUMO then applies the commanded
speed with its Euler update. The cases cover no delay, every regime of (9) over several episodes
(including a delay beyond tau_max), random delays with packet loss, and a heterogeneous convoy,
under both formulations. Follower positions must agree to 1e-9 m at every step.
"""

import shutil

import numpy as np
import pytest

from vc_traci.config import load_scenario
from vc_traci.control.channel import CombinedDelays, DelayEpisode, DelayEpisodes, RandomDelays
from vc_traci.standalone import LeaderProfile, simulate_convoys
from vc_traci.sumo import connection
from vc_traci.sumo.plugin import VirtualCouplingListener

DT = 0.02
DURATION = 200.0
IDS = ["t.0", "t.1", "t.2"]
# (follower link, t', tau, t''): before, during and after several episodes on both links; the
# last one (3 s) is longer than tau_max = 0.4 s, so the discrete formulation's switch (12) runs.
EPISODES = [
    (0, 20.0, 0.4, 60.0),
    (1, 30.0, 0.2, 45.0),
    (0, 90.0, 3.0, 125.0),
    (1, 100.0, 0.4, 140.0),
]
MIXED_TYPES = """
  <vType id="long6" vClass="subway" length="150" minGap="10" maxSpeed="30" decel="1.3"
         emergencyDecel="1.6" sigma="0" carFollowModel="Rail" trainType="custom" mass="560000"
         massFactor="1" maxTraction="1000.0" maxPower="30000" resCoef_constant="6.0"
         resCoef_linear="0.4" resCoef_quadratic="0.008"/>
  <vType id="short4" vClass="subway" length="80" minGap="10" maxSpeed="30" decel="1.2"
         emergencyDecel="1.5" sigma="0" carFollowModel="Rail" trainType="custom" mass="250000"
         massFactor="1" maxTraction="500.0" maxPower="30000" resCoef_constant="3.0"
         resCoef_linear="0.2" resCoef_quadratic="0.004"/>
"""
MIXED_TRAINS = {
    "long6": dict(mass_kg=560000.0, length_m=150.0, service_brake=1.3, emergency_brake=1.6),
    "short4": dict(mass_kg=250000.0, length_m=80.0, service_brake=1.2, emergency_brake=1.5),
}
MIXED_ORDER = ["long6", "short4", "long6"]  # a 6-car train behind a 4-car one, and the reverse


def _scenario(straight, tmp_path, formulation, episodes, mixed):
    d = tmp_path / "straight"
    shutil.copytree(straight, d)
    toml = (
        (d / "vc.toml")
        .read_text()
        .replace("[controller]\n", f'[controller]\nformulation = "{formulation}"\n')
    )
    for link, t1, tau, t2 in episodes:
        toml += (
            f'\n[[t2t.delays]]\nfollower = "{IDS[link + 1]}"\n'
            f"start_s = {t1}\ntau_s = {tau}\nend_s = {t2}\n"
        )
    if mixed:
        rou = (d / "straight.rou.xml").read_text()
        rou = rou.replace('<route id="r"', MIXED_TYPES + '  <route id="r"')
        rou = rou.replace('departPos="310"', 'departPos="260"').replace(
            'departPos="200"', 'departPos="170"'
        )
        for vid, vtype in zip(IDS, MIXED_ORDER, strict=True):
            rou = rou.replace(f'id="{vid}" type="metro"', f'id="{vid}" type="{vtype}"')
        (d / "straight.rou.xml").write_text(rou)
        for vtype, params in MIXED_TRAINS.items():
            toml += f"\n[trains.{vtype}]\n" + "".join(f"{k} = {v}\n" for k, v in params.items())
    (d / "vc.toml").write_text(toml)
    return load_scenario(d)


def _sumo_positions(scenario, delay_model):
    profile = LeaderProfile()
    api = connection.start(
        [
            "-c",
            str(scenario.sumocfg),
            "--step-length",
            str(DT),
            "--no-warnings",
            "true",
            "--time-to-teleport",
            "-1",
        ]
    )
    try:
        # The plugin as a user would attach it: a step listener on their own loop.
        vc = VirtualCouplingListener(api, scenario, delay_model=delay_model)
        listener_id = api.addStepListener(vc)
        positions, speeds, commanded = [], [], []
        t0 = None
        while True:
            api.simulationStep()
            if t0 is None:
                t0 = vc.time_s
                api.vehicle.setSpeedMode("t.0", 0)
            k = int(round((vc.time_s - t0) / DT))
            if k > int(round(DURATION / DT)):
                break
            rows = [vc.row_of[i] for i in IDS]
            positions.append(vc.position[rows].copy())
            speeds.append([api.vehicle.getSpeed(i) for i in IDS])
            commanded.append(vc.last_command_mps.copy())
            v0 = vc.speed[rows[0]]
            a0 = profile.acceleration(k * DT, v0, DT)
            api.vehicle.setSpeed("t.0", float(max(v0 + a0 * DT, 0.0)))
    finally:
        api.removeStepListener(listener_id)
        api.close()
    return t0, np.array(positions), np.array(speeds), np.array(commanded), vc


CASES = [
    ("paper", "none", False),
    ("paper", "episodes", False),
    ("discrete", "episodes", True),
    ("discrete", "random_loss", True),
]


@pytest.mark.parametrize("formulation, delays, mixed", CASES)
def test_follower_positions_match_standalone_step_by_step(
    straight_scenario, tmp_path, formulation, delays, mixed
):
    episodes = EPISODES if delays == "episodes" else []
    scenario = _scenario(straight_scenario, tmp_path, formulation, episodes, mixed)

    def model():
        if delays != "random_loss":
            return None
        # Random delays up to 0.4 s, 10 % loss, and a 3 s episode: the same seed on both paths.
        return CombinedDelays(
            [RandomDelays(0.4, 0.1, seed=7), DelayEpisodes([DelayEpisode(1, 80.0, 3.0, 110.0)])]
        )

    t0, sumo_p, speeds, commanded, vc = _sumo_positions(scenario, model())
    formation = [scenario.train_for(scenario.vehicles[v].vtype) for v in IDS]
    ref_delays = model()
    if ref_delays is None and episodes:
        ref_delays = DelayEpisodes([DelayEpisode(*e) for e in episodes])
    ref = simulate_convoys(
        formation,
        scenario.controller,
        dt_s=DT,
        duration_s=DURATION,
        delays=ref_delays,
        start_time_s=t0,
        speed_limit_mps=30.0,
    )
    ref_p = ref.columns["position"]
    assert sumo_p.shape == ref_p.shape
    err = np.abs((sumo_p - sumo_p[:1]) - (ref_p - ref_p[:1]))
    assert err[:, 0].max() < 1e-9  # the leader is the same by construction
    assert err[:, 1:].max() < 1e-9, f"max follower position error {err[:, 1:].max():.3e} m"
    # SUMO applies the commanded speed exactly in the next step.
    np.testing.assert_allclose(speeds[1:, 1:], commanded[:-1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(speeds[:, 1:], ref.columns["speed"][:, 1:], rtol=0, atol=1e-9)
    # The delays really happened on the SUMO path: the followers saw stale data.
    stale = ref.columns["delayed"][:, 1:].sum()
    assert (stale > 0) == (delays != "none")
    assert vc.infeasible_steps == int(ref.infeasible_steps.sum())
