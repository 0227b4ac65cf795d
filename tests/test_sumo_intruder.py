"""A train that is not the follower's predecessor stands between the two: the follower stops
behind it. The RBD only knows the predecessor, so what keeps the follower off the train in
between is the movement authority's bound from SUMO's leader (issue 12's leader handling)."""

from pathlib import Path

from conftest import build_net, run_python_json

ROOT = Path(__file__).resolve().parents[1]
VTYPE = """<vType id="metro" vClass="subway" length="100" minGap="10" maxSpeed="22.22"
 decel="1.5" emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom"
 mass="383000" massFactor="1" maxTraction="766.0" maxPower="17100" resCoef_constant="4.50408"
 resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/>"""

CHILD = """
import dataclasses, json, sys
from vc_traci.config import load_scenario
from vc_traci.sumo.runner import run_scenario
r = run_scenario(load_scenario(sys.argv[1]), sys.argv[2], progress=False)
print(json.dumps(r.summary))
"""


def _line_with_a_train_between(tmp_path: Path) -> Path:
    """A 4 km single track with no signals. The predecessor P departs at 1,000 m and runs
    off; X, a SUMO-driven train outside the convoy, stands at 600 m (a 120 s stop); the
    follower F departs at 250 m, behind X."""
    d = tmp_path / "intruder"
    d.mkdir()
    build_net(
        d,
        "n",
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="4000" y="0"/></nodes>',
        '<edges><edge id="e" from="a" to="b" numLanes="1" speed="22.22" allow="subway"/></edges>',
    )
    (d / "r.rou.xml").write_text(
        f'<routes>{VTYPE}<route id="r" edges="e"/>'
        '<vehicle id="P" type="metro" route="r" depart="0" departPos="1000" departSpeed="0"'
        ' arrivalPos="max"/>'
        '<vehicle id="X" type="metro" route="r" depart="0" departPos="600" departSpeed="0"'
        ' arrivalPos="max" insertionChecks="none"><stop lane="e_0" endPos="600"'
        ' duration="120"/></vehicle>'
        '<vehicle id="F" type="metro" route="r" depart="0" departPos="250" departSpeed="0"'
        ' arrivalPos="max" insertionChecks="none"/></routes>'
    )
    (d / "s.sumocfg").write_text(
        '<configuration><input><net-file value="n.net.xml"/><route-files value="r.rou.xml"/>'
        '</input><time><begin value="0"/><end value="300"/><step-length value="0.1"/></time>'
        '<processing><collision.action value="warn"/><collision.mingap-factor value="0"/>'
        "</processing></configuration>"
    )
    (d / "vc.toml").write_text(
        'sumocfg = "s.sumocfg"\nstep_length_s = 0.1\n[controller]\nformulation = "discrete"\n'
        '[convoys]\nexplicit = [["P", "F"]]\n'
    )
    return d


def test_the_follower_stops_behind_a_train_that_is_not_its_predecessor(tmp_path):
    folder = _line_with_a_train_between(tmp_path)
    out = tmp_path / "out"
    s = run_python_json(CHILD, folder, out, cwd=ROOT, timeout=120)
    assert s["collisions"] == 0
    from vc_traci.outputs import read_table

    traj = read_table(out, "trajectory")
    f, x = traj[traj["train"] == "F"], traj[traj["train"] == "X"]
    both = f.merge(x, on="time", suffixes=("_f", "_x"))
    gap = both["position_x"] - 100.0 - both["position_f"]  # X's rear - F's front
    # F moved up behind X while X stood (it is under control: its predecessor ran away) ...
    assert both["speed_f"].max() > 1.0 and gap.min() < 50.0
    # ... and never came closer to X than d0 less a centimetre.
    assert gap.min() > 0.0
