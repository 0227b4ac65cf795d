"""The SUMO path keeps the RBD under the faults that broke it (issue 8), with real libsumo.

Each run is a shortened metro_line_one_way (or the straight test track); the margin is both the
recorder's and one recomputed from a trajectory sampled every step.
"""

import json
import shutil

import pytest

from vc_traci.config import load_scenario
from vc_traci.errors import ConfigError
from vc_traci.outputs import read_table
from vc_traci.studies.safety import run_fault, write_fault_scenario
from vc_traci.sumo import connection
from vc_traci.sumo.plugin import VirtualCouplingListener
from vc_traci.sumo.runner import run_scenario

INVALID = -1073741824.0
METRO = "sumo_scenarios/metro_line_one_way"


def _use_discrete(folder):
    """The straight test track's vc.toml with the discrete formulation."""
    toml = (folder / "vc.toml").read_text()
    (folder / "vc.toml").write_text(
        toml.replace("[controller]\n", '[controller]\nformulation = "discrete"\n')
    )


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


def test_listener_refuses_the_ballistic_update(straight_scenario):
    """The Rail model and the moved-train check (odometer += speed * dt) need SUMO's Euler
    update: a SUMO started with step-method.ballistic is a one-line ConfigError."""
    scenario = load_scenario(straight_scenario)
    args = ["-c", str(scenario.sumocfg), "--no-warnings", "true", "--time-to-teleport", "-1"]
    api = connection.start([*args, "--step-method.ballistic", "true"])
    try:
        with pytest.raises(ConfigError, match="step-method.ballistic"):
            VirtualCouplingListener(api, scenario)
    finally:
        api.close()


def test_invalid_values_of_teleporting_trains_never_reach_outputs(tmp_path):
    """The --no-vc baseline with quick teleports: vehicles in transit report SUMO's invalid
    value; it must not appear in the trajectory or summary.json."""
    scenario = load_scenario(METRO)
    from dataclasses import replace

    scenario = replace(scenario, end_s=400.0, trajectory_every_s=0.1)
    out = tmp_path / "base"
    run_scenario(
        scenario, out, vc=False, progress=False, extra_sumo_args=["--time-to-teleport", "2"]
    )
    log = (out / "sumo" / "sumo.log").read_text()
    assert "Teleporting vehicle" in log  # the test exercises teleports
    traj = read_table(out, "trajectory")
    numbers = traj.select_dtypes("number").to_numpy()
    assert not (numbers <= INVALID / 2).any()
    assert str(int(INVALID)) not in (out / "summary.json").read_text()
    for column in ("train", "edge"):
        assert not traj[column].str.contains(str(int(INVALID))).any()


def test_follower_runs_off_the_end_behind_its_predecessor(straight_scenario, tmp_path):
    """The leader leaves the straight track at line speed; the followers run off behind it
    without braking beyond SB (before: EB braking to a virtual stop beyond the route end)."""
    d = tmp_path / "straight"
    shutil.copytree(straight_scenario, d)
    _use_discrete(d)
    out = tmp_path / "out"
    result = run_scenario(load_scenario(d), out, progress=False)
    s = json.loads((out / "summary.json").read_text())
    assert s["collisions"] == 0 and s["infeasible_steps"] == 0
    assert s["follower_eb_steps"] == 0 and s["sumo_emergency_braking_warnings"] == 0
    assert s["max_follower_decel_mps2"] <= 1.5 + 1e-6
    traj = result.recorder.trajectory()
    last = traj.groupby("train").speed.last()
    assert (last >= 29.9).all(), last  # every train left at line speed (30 m/s), unbraked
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


def test_route_file_not_sorted_by_depart_is_refused(metro_copy, capsys):
    """SUMO silently ignores a vehicle of a route file that departs before one above it; a
    convoy member must not be ignored (before: a run 'controlling' no follower, exit 0)."""
    rou = metro_copy / "metro.rou.xml"
    text = rou.read_text()
    text = text.replace(
        'id="c00.1" type="metro" route="line" depart="0"',
        'id="c00.1" type="metro" route="line" depart="0"',
        1,
    )
    # Move convoy c00's last train after convoy c01 (which departs later).
    import re

    block = re.search(r'    <vehicle id="c00\.2".*?</vehicle>\n', text, re.S).group(0)
    text = text.replace(block, "")
    anchor = re.search(r'    <vehicle id="c01\.2".*?</vehicle>\n', text, re.S).group(0)
    text = text.replace(anchor, anchor + block)
    rou.write_text(text)
    from vc_traci.cli import main

    assert main(["run", str(metro_copy), "--no-progress", "--out", str(metro_copy / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "c00.2" in err[0] and "sorted" in err[0], err


def test_run_disables_every_teleport_option(tmp_path, metro_copy):
    from vc_traci.sumo.plugin import TELEPORT_OPTIONS
    from vc_traci.sumo.runner import sumo_args

    args = sumo_args(load_scenario(METRO), tmp_path)
    for option in TELEPORT_OPTIONS:
        assert args[args.index(f"--{option}") + 1] == "-1"
    # A sumocfg that enables a teleport option still runs: the command line overrides it.
    cfg = metro_copy / "metro.sumocfg"
    cfg.write_text(
        cfg.read_text().replace(
            "<processing>",
            '<processing><time-to-teleport.railsignal-deadlock value="100"/>'
            '<time-to-teleport value="300"/>',
        )
    )
    scenario = load_scenario(metro_copy)
    from dataclasses import replace

    run_scenario(replace(scenario, end_s=60.0), tmp_path / "out", progress=False)
    assert (tmp_path / "out" / "summary.json").exists()


def test_recorder_counts_overlaps_itself(straight_scenario, tmp_path):
    """SUMO misses an overlap across an edge boundary; the recorder counts every true gap < 0.
    Here the leader stops dead at line speed (far beyond EB): the followers cannot avoid it."""
    from vc_traci.sumo.recorder import RunRecorder

    scenario = load_scenario(straight_scenario)
    api = connection.start(
        [
            "-c",
            str(scenario.sumocfg),
            "--step-length",
            "0.1",
            "--no-warnings",
            "true",
            "--time-to-teleport",
            "-1",
            "--collision.action",
            "warn",
        ]
    )
    try:
        vc = VirtualCouplingListener(api, scenario)
        listener_id = api.addStepListener(vc)
        recorder = RunRecorder(vc, 1.0)
        api.vehicle.setSpeedMode("t.0", 0)
        for _ in range(3000):
            api.simulationStep()
            recorder.update()
            v0 = vc.speed[vc.row_of["t.0"]]
            api.vehicle.setSpeed("t.0", 0.0 if vc.time_s > 60.0 else min(v0 + 0.08, 20.0))
    finally:
        api.removeStepListener(listener_id)
        api.close()
    assert recorder.overlaps >= 1
    assert recorder.min_margin < 0


def test_followers_leave_when_their_predecessor_arrives_at_rest(straight_scenario, tmp_path):
    """A leader arriving at rest mid-route (arrivalPos, arrivalSpeed 0): the followers, whose
    route goes on, do not wait behind a phantom for ever; they run to their route's end."""
    d = tmp_path / "straight"
    shutil.copytree(straight_scenario, d)
    rou = (d / "straight.rou.xml").read_text()
    rou = rou.replace(
        'id="t.0" type="metro" route="r" depart="0"',
        'id="t.0" type="metro" route="r" depart="0" arrivalPos="3000" arrivalSpeed="0"',
    )
    (d / "straight.rou.xml").write_text(rou)
    _use_discrete(d)
    out = tmp_path / "out"
    result = run_scenario(load_scenario(d), out, progress=False)
    s = result.summary
    assert s["collisions"] == 0 and s["true_gap_overlaps"] == 0
    traj = result.recorder.trajectory()
    assert traj[traj.train == "t.0"].position.max() < 3100.0  # the leader left at 3 km
    assert traj[traj.train == "t.2"].position.max() > 5800.0  # the last follower ran to 6 km
    assert s["sim_s"] < 400.0  # ... and every train left before the configured end
