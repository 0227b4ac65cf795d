"""Real-SUMO checks of the plugin step, route geometry and recorder (see tools/mutation_check.py).

A 3 km line with five speed limits (25, 12, 25, 8, 25 m/s; the low ones 80 m long, so that
the two followers are never in one of them together) and one 300 m platform. The leader is
driven from the test loop (speed mode 0, so it ignores the limits): it waits 5 s, stops at the
platform end, dwells 10 s, then runs at 25 m/s to the end of the line. The two followers run
under the plugin; the second starts 150 m behind the first. Everything the plugin and the
recorder report is compared with values computed here from the raw state.
"""

import subprocess

import numpy as np
import pytest

from analysis import metrics
from vc_traci.config import load_scenario
from vc_traci.sumo import connection
from vc_traci.sumo.plugin import VirtualCouplingListener
from vc_traci.sumo.recorder import RunRecorder

DT = 0.1
LIMITS = [25.0, 12.0, 25.0, 8.0, 25.0]  # e1..e5
LENGTHS = [1500.0, 80.0, 1000.0, 80.0, 300.0]
PLATFORM = (800.0, 1100.0)  # on e1
FOLLOWER_MAX_SPEED = 20.0
IDS = ["t.0", "t.1", "t.2"]

NODES = "<nodes>\n" + "\n".join(
    f'  <node id="n{i}" x="{x}" y="0"/>' for i, x in enumerate(np.cumsum([0.0] + LENGTHS))
) + "\n</nodes>"  # fmt: skip
EDGES = "<edges>\n" + "\n".join(
    f'  <edge id="e{i + 1}" from="n{i}" to="n{i + 1}" numLanes="1" speed="{v}" allow="subway"/>'
    for i, v in enumerate(LIMITS)
) + "\n</edges>"  # fmt: skip
VTYPE = (
    'vClass="subway" length="100" minGap="10" decel="1.5" emergencyDecel="1.8" sigma="0" '
    'carFollowModel="Rail" trainType="custom" mass="383000" massFactor="1" maxTraction="766.0" '
    'maxPower="30000" resCoef_constant="4.50408" resCoef_linear="0.29726928" '
    'resCoef_quadratic="0.006128"'
)
ROUTES = f"""<routes>
  <vType id="lead" maxSpeed="30" {VTYPE}/>
  <vType id="metro" maxSpeed="{FOLLOWER_MAX_SPEED}" {VTYPE}/>
  <route id="r" edges="e1 e2 e3 e4 e5"/>
  <vehicle id="t.0" type="lead" route="r" depart="0" departPos="520" departSpeed="0"/>
  <vehicle id="t.1" type="metro" route="r" depart="0" departPos="410" departSpeed="0"
           insertionChecks="none"/>
  <vehicle id="t.2" type="metro" route="r" depart="0" departPos="160" departSpeed="0"
           insertionChecks="none"/>
</routes>"""
ADDITIONAL = f"""<additional>
  <busStop id="P" lane="e1_0" startPos="{PLATFORM[0]}" endPos="{PLATFORM[1]}"/>
</additional>"""
CFG = """<configuration>
  <input><net-file value="line.net.xml"/><route-files value="line.rou.xml"/>
    <additional-files value="line.add.xml"/></input>
  <time><begin value="0"/><end value="600"/></time>
  <processing><collision.mingap-factor value="0"/></processing>
  <report><no-step-log value="true"/><no-warnings value="true"/></report>
</configuration>"""
VC = """sumocfg = "line.sumocfg"
step_length_s = 0.1
[controller]
d0_m = 10.0
eps_c_s = 5.0
[convoys]
explicit = [["t.0", "t.1", "t.2"]]
"""


@pytest.fixture(scope="module")
def line(tmp_path_factory):
    import sumolib

    connection.ensure_sumo_home()
    d = tmp_path_factory.mktemp("limits_line")
    (d / "line.nod.xml").write_text(NODES)
    (d / "line.edg.xml").write_text(EDGES)
    subprocess.run(
        [sumolib.checkBinary("netconvert"), "-n", "line.nod.xml", "-e", "line.edg.xml",
         "-o", "line.net.xml"],
        cwd=d, check=True, capture_output=True,
    )  # fmt: skip
    (d / "line.rou.xml").write_text(ROUTES)
    (d / "line.add.xml").write_text(ADDITIONAL)
    (d / "line.sumocfg").write_text(CFG)
    (d / "vc.toml").write_text(VC)
    return d


@pytest.fixture(scope="module", params=[True, False], ids=["compiled", "numpy"])
def run(line, request):
    scenario = load_scenario(line)
    api = connection.start(
        ["-c", str(scenario.sumocfg), "--step-length", str(DT), "--time-to-teleport", "-1"]
    )
    rec = {"pos": [], "speed": [], "time": [], "margin": np.inf, "overspeed": -np.inf}
    rec["overspeed_error"] = 0.0
    rec["infeasible"] = 0
    listener_id = None
    try:
        # Both the compiled step and its numpy reference: each path's speed limits are checked.
        vc = VirtualCouplingListener(api, scenario, compiled=request.param)
        listener_id = api.addStepListener(vc)
        recorder = RunRecorder(vc, 1.0)
        stop_x = PLATFORM[1] - 0.5
        dwell_from = None
        limits = None
        while api.simulation.getMinExpectedNumber() > 0 and api.simulation.getTime() < 600:
            api.simulationStep()
            recorder.update()
            t = vc.time_s
            if "t.0" in vc.row_of and limits is None:
                api.vehicle.setSpeedMode("t.0", 0)
                limits = vc.route_info["t.0"]["limits"]
            rows = [vc.row_of.get(i) for i in IDS]
            rec["time"].append(t)
            rec["pos"].append([np.nan if r is None else vc.position[r] for r in rows])
            rec["speed"].append([np.nan if r is None else vc.speed[r] for r in rows])
            if vc.followers and vc.last_output is not None:
                real, gap, safe = vc.true_spacing()
                if len(real):
                    rec["margin"] = min(rec["margin"], float((gap - safe).min()))
                f = vc.f_rows
                starts = np.array([s for s, _ in limits])
                values = np.array([v for _, v in limits])
                limit = values[np.searchsorted(starts, vc.position[f], side="right") - 1]
                over = vc.speed[f] - limit
                rec["overspeed"] = max(rec["overspeed"], float(over.max()))
                err = float(np.abs(vc.overspeed_mps() - over).max())
                rec["overspeed_error"] = max(rec["overspeed_error"], err)
                rec["infeasible"] += int(np.count_nonzero(~vc.last_output.feasible))
            if "t.0" in vc.row_of:  # drive the leader
                x, v = vc.position[vc.row_of["t.0"]], vc.speed[vc.row_of["t.0"]]
                if t < 5.0:
                    cmd = 0.0
                elif dwell_from is None:
                    cmd = min(v + DT, 25.0, np.sqrt(2.0 * max(stop_x - x, 0.0)))
                    if x > stop_x - 0.05 or (v < 0.01 and x > stop_x - 1.0):
                        dwell_from, cmd = t, 0.0
                elif t < dwell_from + 10.0:
                    cmd = 0.0
                else:
                    cmd = min(v + DT, 25.0)
                api.vehicle.setSpeed("t.0", float(cmd))
        rec["end_s"] = api.simulation.getTime()
        rec["left"] = api.simulation.getMinExpectedNumber() == 0
        recorder.finish()
    finally:
        if listener_id is not None:
            api.removeStepListener(listener_id)
        api.close()
    rec["limits"] = limits
    rec["vc"], rec["recorder"] = vc, recorder
    for key in ("pos", "speed", "time"):
        rec[key] = np.array(rec[key])
    return rec


def test_route_keeps_every_speed_limit_change(run):
    # Every edge's limit holds from its start (junction internal lanes, which have limits of
    # their own, add a few metres at most before it).
    starts = np.array([s for s, _ in run["limits"]])
    values = np.array([v for _, v in run["limits"]])
    edge_starts = np.cumsum([0.0] + LENGTHS[:-1])
    at = [values[np.searchsorted(starts, x + 5.0, side="right") - 1] for x in edge_starts]
    assert at == pytest.approx(LIMITS)
    assert len(run["limits"]) >= len(LIMITS)


def test_followers_obey_track_and_vtype_limits(run):
    assert run["overspeed"] <= 1e-6
    followers = run["speed"][:, 1:]
    assert np.nanmax(followers) <= FOLLOWER_MAX_SPEED + 1e-6
    # The run is not vacuous: the followers do reach the vType limit, the leader 25 m/s.
    assert np.nanmax(followers) > FOLLOWER_MAX_SPEED - 0.1
    assert np.nanmax(run["speed"][:, 0]) > 24.9


def test_followers_run_out_after_their_predecessor(run):
    assert run["left"], f"vehicles still on the network at {run['end_s']} s"


def test_recorder_min_margin_is_over_every_follower_and_step(run):
    assert run["recorder"].min_margin == pytest.approx(run["margin"], abs=1e-9)
    assert np.isfinite(run["margin"])


def test_overspeed_is_measured_against_the_track_limit(run):
    # Per step and follower (against the limit at its front), and its max in the recorder.
    assert run["overspeed_error"] <= 1e-9
    assert run["recorder"].max_overspeed == pytest.approx(run["overspeed"], abs=1e-9)
    assert run["overspeed"] > -1e-3  # some follower runs at a track limit


def test_infeasible_steps_are_counted(run):
    # The paper's formulation (the default) has infeasible steps near standstill
    # (docs/model.md, note 10).
    assert run["infeasible"] > 0
    assert run["vc"].infeasible_steps == run["infeasible"]


def crossing_times(times, pos, line):
    out = []
    for j in range(pos.shape[1]):
        x = pos[:, j]
        k = np.flatnonzero((x[1:] > line) & (x[:-1] <= line))[0] + 1
        out.append(times[k] - DT * (x[k] - line) / (x[k] - x[k - 1]))
    return out


def test_recorder_platform_stops_and_passes(run):
    stops = run["recorder"].stop_events()
    # Every train stops at the platform, once; standing before it (t < 5 s) is no station stop.
    assert sorted(stops.train) == IDS and set(stops.station) == {"P"}
    assert (stops.arrival > 30.0).all()
    assert (stops.departure - stops.arrival > 2.0).all()
    passes = run["recorder"].pass_events().sort_values("time")
    assert list(passes.train) == IDS and set(passes.station) == {"P"}
    expected = crossing_times(run["time"], run["pos"], PLATFORM[1] + 1.0)
    np.testing.assert_allclose(passes.time, expected, atol=1e-6)
    hw = metrics.headway_table(passes)
    np.testing.assert_allclose(hw.headway_s, np.diff(expected), atol=1e-6)
