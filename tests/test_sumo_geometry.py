"""Geometry the metro line does not have: curves inside junctions, departures on a later edge,
followers entering ahead of their predecessor (found by an adversarial run, issue 8)."""

import json

import pytest
from conftest import build_net

from vc_traci.cli import main
from vc_traci.outputs import read_table

VTYPE = """<vType id="metro" vClass="subway" length="100" minGap="10" maxSpeed="22.22"
 decel="1.5" emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom"
 mass="383000" massFactor="1" maxTraction="766.0" maxPower="17100" resCoef_constant="4.50408"
 resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/>"""
VC = """sumocfg = "s.sumocfg"
step_length_s = 0.1
trajectory_every_s = 0.1
[controller]
formulation = "discrete"
[convoys]
explicit = [["c0.0", "c0.1", "c0.2"]]
"""


def _corner(tmp_path, vehicles: str, end: float = 400.0):
    """Three 2 km edges with two 90-degree corners: netconvert gives the junctions' internal
    lanes a limit of about 4.4 m/s, far below the edges' 22.22 m/s."""
    d = tmp_path / "corner"
    d.mkdir()
    build_net(
        d,
        "n",
        '<nodes><node id="A" x="0" y="0"/><node id="B" x="2000" y="0" radius="60"/>'
        '<node id="C" x="2000" y="2000" radius="30"/><node id="D" x="0" y="2000"/></nodes>',
        "<edges>"
        + "".join(
            f'<edge id="e{i}" from="{a}" to="{b}" numLanes="1" speed="22.22" allow="subway"/>'
            for i, (a, b) in enumerate(["AB", "BC", "CD"], start=1)
        )
        + "</edges>",
    )
    (d / "s.rou.xml").write_text(
        f'<routes>{VTYPE}<route id="r" edges="e1 e2 e3"/>{vehicles}</routes>'
    )
    (d / "s.sumocfg").write_text(
        '<configuration><input><net-file value="n.net.xml"/><route-files value="s.rou.xml"/>'
        f'</input><time><begin value="0"/><end value="{end}"/></time><processing>'
        '<collision.action value="warn"/><collision.mingap-factor value="0"/></processing>'
        "</configuration>"
    )
    (d / "vc.toml").write_text(VC)
    return d


def _convoy(positions, extra=("", "", "")):
    out = ""
    for k, pos in enumerate(positions):
        checks = ' insertionChecks="none"' if k else ""
        out += (
            f'<vehicle id="c0.{k}" type="metro" route="r" depart="0" departPos="{pos}" '
            f'departSpeed="0" arrivalPos="max"{checks}{extra[k]}/>'
        )
    return out


def test_followers_keep_the_speed_limits_of_junction_curves(tmp_path):
    """Before: a follower crossed a 4.38 m/s curve at 19.7 m/s and summary.json said 0.0."""
    import sumolib

    d = _corner(tmp_path, _convoy([400, 290, 180]))
    out = tmp_path / "out"
    assert main(["run", str(d), "--out", str(out), "--no-progress"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["collisions"] == 0 and s["true_gap_overlaps"] == 0
    assert s["max_follower_overspeed_mps"] <= 1e-6
    net = sumolib.net.readNet(str(d / "n.net.xml"), withInternal=True)
    limit = {lane.getID(): lane.getSpeed() for e in net.getEdges() for lane in e.getLanes()}
    traj = read_table(out, "trajectory")
    traj = traj[traj.edge.str.startswith(":")]
    assert len(traj) > 0  # the trains crossed the curves
    lanes = traj.edge + "_0"
    followers = traj.train != "c0.0"
    over = traj.speed[followers] - lanes[followers].map(limit)
    assert over.max() <= 1e-9, over.max()


def test_a_follower_departing_on_a_later_edge_gets_its_route_coordinate(tmp_path):
    """departEdge="1": before, its coordinate was 2 km off (+1100 m margin, yet a collision)."""
    d = _corner(
        tmp_path,
        _convoy(
            [1500, 1390, 1280], extra=(' departEdge="1"', ' departEdge="1"', ' departEdge="1"')
        ),
    )
    out = tmp_path / "out"
    assert main(["run", str(d), "--out", str(out), "--no-progress"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["collisions"] == 0 and s["true_gap_overlaps"] == 0
    assert abs(s["min_rbd_margin_m"]) < 1.0  # they start d0 apart: margin 0, not 1100 m
    traj = read_table(out, "trajectory")
    first = traj[traj.time == traj.time.min()].set_index("train").position
    assert first["c0.0"] == pytest.approx(2000.0 + 1500.0, abs=30.0)  # e1 is ~2 km long


@pytest.mark.parametrize("pos", ["random_free", "free"])
def test_a_follower_inserted_ahead_of_its_predecessor_is_refused(tmp_path, capsys, pos):
    """departPos keywords cannot be checked on load; the handover check refuses the entry."""
    d = _corner(tmp_path, _convoy([400, pos, 180]))
    out = tmp_path / "out"
    assert main(["run", str(d), "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "c0.1" in err[0] and "safe gap" in err[0], err
    assert not (out / "summary.json").exists()
