"""The SUMO path keeps the RBD under the faults that broke it (issue 8), with real libsumo.

Each run is a shortened metro_line (or the straight test track); the margin is both the
recorder's and one recomputed from a trajectory sampled every step.
"""

import json
import shutil

import pandas as pd
import pytest

from vc_traci.config import load_scenario
from vc_traci.errors import ConfigError
from vc_traci.safety import run_fault, write_fault_scenario
from vc_traci.sumo import connection
from vc_traci.sumo.plugin import VirtualCouplingListener
from vc_traci.sumo.runner import run_scenario

INVALID = -1073741824.0
METRO = "sumo_scenarios/metro_line"


def _assert_safe(row):
    assert row["collisions"] == 0, row
    assert row["min_rbd_margin_m"] >= -0.01, row
    assert row["recomputed_min_margin_m"] >= -0.01, row
    assert row["teleports"] == 0, row


@pytest.mark.parametrize("dt", [0.1, 0.2])
def test_delays_on_every_link(dt):
    """3 s delays, 20 s episodes every 90 s on every link: before, -0.13 m at dt 0.2."""
    row = run_fault(METRO, "delays_every_link", dt, end_s=900.0)
    _assert_safe(row)
    assert row["follower_eb_steps"] == 0 and row["sumo_emergency_braking_warnings"] == 0


def test_leader_dwelling_longer_than_time_to_teleport():
    """A 400 s dwell: before, SUMO teleported the waiting follower past it (margin -390 m)."""
    row = run_fault(METRO, "long_dwell", 0.2, end_s=900.0)
    _assert_safe(row)


def test_leader_braking_beyond_the_default_eb_runs_safely_when_declared():
    """Leaders with decel 2.5 / emergencyDecel 3.0 and EB = 3.0 declared for them."""
    row = run_fault(METRO, "hard_braking_leader", 0.1, end_s=700.0)
    _assert_safe(row)


def test_listener_refuses_a_sumo_that_teleports(straight_scenario):
    scenario = load_scenario(straight_scenario)
    api = connection.start(["-c", str(scenario.sumocfg), "--no-warnings", "true"])
    try:
        with pytest.raises(ConfigError, match="time-to-teleport"):
            VirtualCouplingListener(api, scenario)
        VirtualCouplingListener(api, scenario, control=False)  # the baseline may teleport
    finally:
        api.close()


def test_invalid_values_of_teleporting_trains_never_reach_outputs(tmp_path):
    """The --no-vc baseline with quick teleports: vehicles in transit report SUMO's invalid
    value; it must not appear in trajectory.csv or summary.json."""
    scenario = load_scenario(METRO)
    from dataclasses import replace

    scenario = replace(scenario, end_s=400.0, trajectory_every_s=0.1)
    out = tmp_path / "base"
    run_scenario(
        scenario, out, vc=False, progress=False, extra_sumo_args=["--time-to-teleport", "2"]
    )
    log = (out / "sumo" / "sumo.log").read_text()
    assert "Teleporting vehicle" in log  # the test exercises teleports
    traj = pd.read_csv(out / "trajectory.csv")
    numbers = traj.select_dtypes("number").to_numpy()
    assert not (numbers <= INVALID / 2).any()
    assert str(int(INVALID)) not in (out / "summary.json").read_text()
    assert str(int(INVALID)) not in (out / "trajectory.csv").read_text()


def test_follower_runs_off_the_end_behind_its_predecessor(straight_scenario, tmp_path):
    """The leader leaves the straight track at line speed; the followers run off behind it
    without braking beyond SB (before: EB braking to a virtual stop beyond the route end)."""
    d = tmp_path / "straight"
    shutil.copytree(straight_scenario, d)
    toml = (
        (d / "vc.toml")
        .read_text()
        .replace("[controller]\n", '[controller]\nformulation = "discrete"\n')
    )
    (d / "vc.toml").write_text(toml)
    out = tmp_path / "out"
    result = run_scenario(load_scenario(d), out, progress=False)
    s = json.loads((out / "summary.json").read_text())
    assert s["collisions"] == 0 and s["infeasible_steps"] == 0
    assert s["follower_eb_steps"] == 0 and s["sumo_emergency_braking_warnings"] == 0
    assert s["max_follower_decel_mps2"] <= 1.5 + 1e-6
    traj = result.recorder.trajectory()
    last = traj.groupby("train").speed.last()
    assert (last > 20.0).all(), last  # every train left the track at speed
    assert s["sim_s"] < 400.0  # ... and the run ended when they had all left


def test_fault_scenarios_are_what_they_say(tmp_path):
    d = write_fault_scenario(METRO, tmp_path / "delays", "delays_every_link")
    s = load_scenario(d)
    assert {x.follower for x in s.delays} == set(s.predecessor)
    long = [x for x in s.delays if x.tau_s == 3.0]
    assert {x.follower for x in long} == set(s.predecessor)
    assert all(x.end_s - x.start_s == 20.0 for x in long)
    d = write_fault_scenario(METRO, tmp_path / "hard", "hard_braking_leader")
    s = load_scenario(d)
    leader_types = {s.vehicles[c[0]].vtype for c in s.convoys}
    assert leader_types == {"metro_hard"}
    assert s.train_for("metro_hard").emergency_brake == 3.0
    text = (d / "metro.rou.xml").read_text()
    assert 'id="metro_hard"' in text and 'emergencyDecel="3.0"' in text
    d = write_fault_scenario(METRO, tmp_path / "dwell", "long_dwell")
    assert 'duration="400.0"' in (d / "metro.rou.xml").read_text()
