"""Routes changed during the run, from the user's own TraCI loop (issue 11): the follower's
speed limits and path follow its current route, and a follower whose predecessor's path
diverges from its own is released to SUMO before the signal that protects the split."""

import json
import subprocess
import sys
import textwrap

import pytest
from conftest import build_net

VTYPE = """<vType id="metro" vClass="subway" length="100" minGap="10" maxSpeed="22.22"
 decel="1.5" emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom"
 mass="383000" massFactor="1" maxTraction="766.0" maxPower="17100" resCoef_constant="4.50408"
 resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/>"""


def _split(tmp_path):
    """A 2 km trunk (signals at 1 km and at the split, 2 km) that splits into branch C
    (22.22 m/s) and branch D (11.11 m/s), each 1.5 km; a convoy of two on trunk -> C."""
    d = tmp_path / "split"
    d.mkdir()
    edges = [
        ("t0", "a", "b", 22.22),
        ("t1", "b", "s", 22.22),
        ("C", "s", "c", 22.22),
        ("D", "s", "d", 11.11),
    ]
    build_net(
        d,
        "n",
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="1000" y="0" type="rail_signal"/>'
        '<node id="s" x="2000" y="0" type="rail_signal"/>'
        '<node id="c" x="3500" y="150"/><node id="d" x="3500" y="-150"/></nodes>',
        "<edges>"
        + "".join(
            f'<edge id="{e}" from="{a}" to="{b}" numLanes="1" speed="{v}" allow="subway"/>'
            for e, a, b, v in edges
        )
        + "</edges>",
        "--no-turnarounds",
        "true",
    )
    (d / "s.rou.xml").write_text(
        f'<routes>{VTYPE}<route id="r" edges="t0 t1 C"/>'
        '<vehicle id="k.0" type="metro" route="r" depart="0" departPos="300" departSpeed="0"'
        ' arrivalPos="max"/>'
        '<vehicle id="k.1" type="metro" route="r" depart="0" departPos="190" departSpeed="0"'
        ' arrivalPos="max" insertionChecks="none"/></routes>'
    )
    (d / "s.sumocfg").write_text(
        '<configuration><input><net-file value="n.net.xml"/><route-files value="s.rou.xml"/>'
        '</input><time><begin value="0"/><end value="400"/><step-length value="0.1"/></time>'
        "<processing>"
        '<collision.action value="warn"/><collision.mingap-factor value="0"/>'
        '<time-to-teleport value="-1"/></processing></configuration>'
    )
    (d / "vc.toml").write_text(
        'sumocfg = "s.sumocfg"\nstep_length_s = 0.1\n[controller]\nformulation = "discrete"\n'
        '[convoys]\nexplicit = [["k.0", "k.1"]]\n'
    )
    return d


LOOP = textwrap.dedent(
    """
    import json, sys
    import libsumo as traci
    from vc_traci.config import load_scenario
    from vc_traci.sumo.connection import ensure_sumo_home, sumo_binary
    from vc_traci.sumo.plugin import VirtualCouplingListener
    ensure_sumo_home()
    folder, reroute, options = sys.argv[1], json.loads(sys.argv[2]), json.loads(sys.argv[3])
    traci.start([sumo_binary(), "-c", folder + "/s.sumocfg", "--no-step-log", "true",
                 "--collision-output", folder + "/coll.xml"])
    vc = VirtualCouplingListener(traci, load_scenario(folder), **options)
    traci.addStepListener(vc)
    over, min_margin, collisions, released_at = 0.0, 1e9, 0, None
    while traci.simulation.getMinExpectedNumber() > 0 and traci.simulation.getTime() < 400:
        t = traci.simulation.getTime()
        if abs(t - 20.0) < 1e-6:
            for vid, edge in reroute.items():
                traci.vehicle.changeTarget(vid, edge)
        traci.simulationStep()
        collisions += traci.simulation.getCollidingVehiclesNumber()
        if vc.followers:
            over = max(over, float(max(vc.overspeed_mps().max(), 0.0)))
            m = vc.rbd_margins()
            if m.size:
                min_margin = min(min_margin, float(m.min()))
        if released_at is None and vc.coupling_events:
            released_at = traci.vehicle.getLanePosition("k.1"), traci.vehicle.getRoadID("k.1")
    events = [list(e) for e in vc.coupling_events]
    traci.close()
    print(json.dumps({"overspeed": over, "min_margin": min_margin, "collisions": collisions,
                      "events": events, "released_at": released_at,
                      "unexpected": vc.unexpected_route_changes}))
    """
)


def _run(folder, reroute: dict, **options) -> dict:
    proc = subprocess.run(
        [sys.executable, "-c", LOOP, str(folder), json.dumps(reroute), json.dumps(options)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_whole_convoy_rerouted_keeps_coupled_and_follows_the_new_limits(tmp_path):
    r = _run(_split(tmp_path), {"k.0": "D", "k.1": "D"})
    assert r["events"] == []  # same path: still coupled
    assert r["collisions"] == 0 and r["min_margin"] >= -1e-9
    # Branch D is 11.11 m/s: the follower meets it (its old route C allowed 22.22 m/s).
    assert r["overspeed"] <= 1e-9
    assert r["unexpected"] == 0  # routes read every step: nothing is unexpected


def test_a_loop_that_said_routes_cannot_change_has_a_reroute_counted(tmp_path):
    """``routes_can_change=False`` is a promise of the loop's owner (run_scenario makes it where
    no rerouter exists); a route changed all the same is still found by the check of every
    vehicle's route every ROUTE_CHECK_STEPS, and counted."""
    r = _run(_split(tmp_path), {"k.0": "D", "k.1": "D"}, routes_can_change=False)
    assert r["unexpected"] == 2
    assert r["events"] == []  # both on D: still coupled


@pytest.mark.parametrize("who", ["k.0", "k.1"])
def test_diverging_paths_release_the_follower_before_the_split_signal(tmp_path, who):
    r = _run(_split(tmp_path), {who: "D"})
    assert r["collisions"] == 0 and r["min_margin"] >= -1e-9
    assert len(r["events"]) == 1
    t, kind, follower, pred, edge, pos, reason = r["events"][0]
    assert (kind, follower, pred) == ("decoupling", "k.1", "k.0")
    # Released at its release point, or earlier once its predecessor is wholly on the other
    # branch (the follower had held back to open the gap to SUMO's following distance).
    assert reason in ("paths diverge ahead", "predecessor past the divergence")
    # Released on the trunk, before the split signal at the end of t1 (trunk coordinate
    # 2000 m + internal lane): far enough to brake for it at SB.
    assert edge in ("t0", "t1") and pos < 2000.0


def _dynamic(folder, routes=("t0 t1 C", "t0 t1 D"), min_common_m=300.0):
    """The split network with two independent trains (no [convoys]) and dynamic coupling."""
    (folder / "s.rou.xml").write_text(
        f'<routes>{VTYPE}<route id="r0" edges="{routes[0]}"/><route id="r1" edges="{routes[1]}"/>'
        '<vehicle id="k.0" type="metro" route="r0" depart="0" departPos="300" departSpeed="0"'
        ' arrivalPos="max"/>'
        '<vehicle id="k.1" type="metro" route="r1" depart="0" departPos="190" departSpeed="0"'
        ' arrivalPos="max" insertionChecks="none"/></routes>'
    )
    (folder / "vc.toml").write_text(
        'sumocfg = "s.sumocfg"\nstep_length_s = 0.1\n[controller]\nformulation = "discrete"\n'
        f'[coupling]\nmode = "dynamic"\nmin_common_m = {min_common_m}\n'
    )
    return folder


def test_dynamic_coupling_joins_on_the_trunk_and_releases_before_the_split(tmp_path):
    r = _run(_dynamic(_split(tmp_path)), {})
    assert r["collisions"] == 0 and r["min_margin"] >= -1e-9
    kinds = [(e[1], e[2], e[3]) for e in r["events"]]
    assert kinds == [("coupling", "k.1", "k.0"), ("decoupling", "k.1", "k.0")]
    coupled_at, released_at = r["events"][0][5], r["events"][1][5]
    # Coupled on the trunk with at least min_common_m of common path ahead of k.0, released
    # before the split signal (trunk coordinate 2000 m).
    assert coupled_at < released_at < 2000.0
    assert r["events"][1][6] in ("paths diverge ahead", "predecessor past the divergence")


def test_dynamic_coupling_keeps_a_convoy_on_one_path(tmp_path):
    r = _run(_dynamic(_split(tmp_path), routes=("t0 t1 C", "t0 t1 C")), {})
    assert r["collisions"] == 0 and r["min_margin"] >= -1e-9
    assert [(e[1], e[2]) for e in r["events"]] == [("coupling", "k.1")]
