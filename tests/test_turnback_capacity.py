"""Capacity of a line that turns back: the saturated demand of a circulating line, the theory
of its legs and turnbacks (vc_traci/studies/theory.py), each checked against real SUMO runs.

The saturated copies of a circulating route run out, turn back once and run back
(``capacity._one_turnback``). The theory splits the route where it reverses: the leg after a
turnback starts with the trains that come out of the pocket, and the turnback is a place of
its own (its cycle with the way beyond it clear)."""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from vc_traci.config import load_scenario
from vc_traci.outputs import read_table
from vc_traci.studies import theory as th
from vc_traci.studies.capacity import run_in_child, station_policy_for, write_saturated_scenario
from vc_traci.studies.compare import measure, name_tied_bottleneck

ROOT = Path(__file__).resolve().parents[1]
FLAGSHIP = ROOT / "sumo_scenarios" / "metro_line"


def test_saturated_copies_of_a_circulating_line_turn_back_once(tmp_path):
    """The flagship's routes make two round trips with a layover ``until``: each saturated
    copy keeps the first round trip (out, pE, back) with its 24 calls, no ``until``, its
    leader inserted under SUMO's checks (the template's insertionChecks="none" would put
    every leader on top of the last), and the VC config keeps the convoy turnback."""
    scenario = replace(load_scenario(FLAGSHIP), station_policy=station_policy_for("train", 3))
    folder = write_saturated_scenario(
        scenario, tmp_path / "vc", "virtual_coupling", 2, convoy_size=3, platforms="train"
    )
    vehicles = list(ET.parse(folder / "saturated.rou.xml").getroot().iter("vehicle"))
    for v in vehicles:
        edges = v.find("route").get("edges").split()
        assert edges[0] == "e01" and edges[-1] == "w27" and edges.count("pE") == 1
        assert "pW" not in edges
        stops = v.findall("stop")
        assert [s.get("busStop") for s in stops][::11] == ["S01_E", "S12_E", "S02_W"]
        assert len(stops) == 24 and not any(s.get("until") for s in stops)
    leaders = [v for v in vehicles if v.get("id").endswith(".0")]
    assert all(v.get("insertionChecks") is None for v in leaders)
    assert all(v.get("insertionChecks") == "none" for v in vehicles if v not in leaders)
    assert 'turnback = "convoy"' in (folder / "vc.toml").read_text()
    legs = th.read_legs(folder)
    assert [len(leg.stations) for leg in legs] == [12, 12]
    assert legs[1].turnback == "pE" and legs[1].stations[0].id == "S12_W"


def test_legs_of_the_flagship():
    """Four legs (two round trips), 12 platforms each; each leg after a turnback begins on the
    pocket's reversed edge, with SUMO's reversal point: braking as hard as it can once its
    rear has left the approach edge, a 100 m train entering at 11.11 m/s halts 140.8 m past
    the approach edge's end (137.8 m into pE, SUMO: 137.9), its new front 410.2 m along -pE."""
    legs = th.read_legs(FLAGSHIP)
    assert [len(leg.stations) for leg in legs] == [12, 12, 12, 12]
    assert [leg.turnback for leg in legs] == ["", "pE", "pW", "pE"]
    assert legs[1].reversed_front_m == pytest.approx(410.16, abs=0.05)
    # a convoy of 3 that turned back as one: 1 m short of the end, d0 + 0.5 m apart
    assert th._convoy_front_m(legs[0].physics, 3, 10.0) == pytest.approx(322.0)


@pytest.fixture(scope="module")
def fixed_block_run(tmp_path_factory):
    root = tmp_path_factory.mktemp("turnback_fb")
    folder = write_saturated_scenario(
        load_scenario(FLAGSHIP), root / "scenario", "fixed_block", 4, duration_s=2400.0
    )
    toml = folder / "vc.toml"  # every step sampled: where each train reverses
    toml.write_text(
        toml.read_text().replace("trajectory_every_s = 2.0", "trajectory_every_s = 0.1")
    )
    run_in_child(str(folder), str(root / "run"), "fixed_block")
    return folder, root / "run"


def test_fixed_block_turnback_theory_matches_sumo(fixed_block_run):
    """Fixed block: trains queue in the pocket for S12_W, the first platform after it (its
    910 m block), which binds: theory 107.1 s, SUMO's steady headways the same within a step;
    each train reverses where the theory has it (within 1 m); the turnback's own cycle (the
    way beyond it clear) is far shorter, so it does not bind."""
    folder, run = fixed_block_run
    table = th.station_headways(folder, "fixed_block", stations=["S12_W"])
    s12w = table[table.station == "S12_W"].iloc[0]
    turnback = table[table.kind == "turnback"].iloc[0]
    headways = read_table(run, "headways")
    sim = headways[headways.station == "S12_W"].headway_s.to_numpy()[2:]
    assert len(sim) >= 5
    assert abs(float(np.median(sim)) - s12w.cycle_s) <= 0.15
    assert turnback.station == "pE" and turnback.cycle_s < 0.5 * s12w.cycle_s
    assert th.bottleneck(table)["station"] == "S12_W"
    # where SUMO reversed each train: its first position on -pE
    traj = read_table(run, "trajectory")
    first = traj[traj.edge == "-pE"].groupby("train").lane_pos.min()
    legs = th.read_legs(folder)
    assert len(first) >= 10
    assert np.abs(first.to_numpy() - legs[1].reversed_front_m).max() < 1.0
    # the simulated rates tie along the westbound line; the theory names which one binds
    places, cap, _, _ = measure(run, "fixed_block", 3, warmup_s=1500.0)
    named = name_tied_bottleneck(cap, places, th.bottleneck(table))
    assert "S12_W" in cap["tied"] and named["bottleneck"] == "S12_W"
    assert named["bottleneck_kind"] == "station"


def _long_pocket(tmp_path) -> Path:
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        from make_two_way import write_two_way
    finally:
        sys.path.remove(str(ROOT / "tools"))
    return write_two_way(
        tmp_path / "line",
        stations=4,
        pocket_m=1500.0,
        groups=(3,),
        trips=1,
        policy="convoy",
        dwell_s=20.0,
    )


@pytest.mark.parametrize(
    ("mode", "place", "kind"),
    [("fixed_block", "S04_W", "station"), ("virtual_coupling", "pE", "turnback")],
)
def test_a_long_pocket_against_sumo(tmp_path, mode, place, kind):
    """A 1.5 km pocket. Under fixed block SUMO reverses a train as soon as it is wholly in
    the pocket, so the pocket's length costs nothing: S04_W, the platform after it, binds
    (theory 84.9 s; without cutting the pocket out of S04_E's section the theory had S04_E
    at 137.9 s, as if each train ran the whole pocket). A convoy of 3 that turns back as one
    runs in to the pocket's end and out again, longer than any platform's cycle: the
    turnback binds. The theory of the binding place (the leader to its stop, the followers
    under the controller, the reversals one a step, the run out until the last rear clears
    the junction) against the saturated run: within 5 %, the same place and kind."""
    scenario = load_scenario(_long_pocket(tmp_path))
    if mode == "virtual_coupling":
        scenario = replace(scenario, station_policy=station_policy_for("train", 3))
    folder = write_saturated_scenario(
        scenario, tmp_path / "sat", mode, 6, convoy_size=3, platforms="train"
    )
    summary = run_in_child(str(folder), str(tmp_path / "run"), mode)
    assert summary["collisions"] == 0 and summary["ended"] == "no_vehicles"
    assert summary["turnbacks"]["reversals"] == 18
    if mode == "virtual_coupling":
        assert summary["turnbacks"]["convoy_turnbacks"] == 6
    table = th.station_headways(folder, mode)
    b = th.bottleneck(table)
    assert (b["station"], b["kind"]) == (place, kind)
    places, cap, _, _ = measure(tmp_path / "run", mode, 6)
    cap = name_tied_bottleneck(cap, places, b)
    assert (cap["bottleneck"], cap["bottleneck_kind"]) == (place, kind)
    assert cap["trains_per_h"] == pytest.approx(b["trains_per_h"], rel=0.05)


@pytest.mark.parametrize("mode", ["fixed_block", "virtual_coupling"])
def test_a_platform_turnback_against_sumo(tmp_path, mode):
    """A terminal platform on the reversing track with a 120 s dwell (a platform turnback):
    each train (under VC each convoy of 3, turning back as one) runs in, dwells there,
    reverses and runs out; the platform is taken until it has left, so its cycle is the
    turnback's, which binds. Theory (the dwell included; before, it was computed as a pocket
    without one) against the saturated run: within 5 %, the turnback named."""
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        from make_two_way import write_two_way
    finally:
        sys.path.remove(str(ROOT / "tools"))
    folder = write_two_way(
        tmp_path / "line", stations=4, groups=(3,), trips=1, policy="convoy", dwell_s=20.0,
        terminal_platforms=True, terminal_dwell_s=120.0,
    )  # fmt: skip
    scenario = load_scenario(folder)
    if mode == "virtual_coupling":
        scenario = replace(scenario, station_policy=station_policy_for("train", 3))
    sat = write_saturated_scenario(
        scenario, tmp_path / "sat", mode, 6, convoy_size=3, platforms="train"
    )
    summary = run_in_child(str(sat), str(tmp_path / "run"), mode)
    assert summary["collisions"] == 0
    table = th.station_headways(sat, mode)
    b = th.bottleneck(table)
    assert (b["station"], b["kind"]) == ("pE", "turnback")
    assert "dwells 120 s at T_E" in b["binding"] or "dwell 120 s at T_E" in b["binding"]
    t_e = table[table.station == "T_E"].iloc[0]
    assert t_e.cycle_s == b["cycle_s"]
    places, cap, _, _ = measure(tmp_path / "run", mode, 6)
    cap = name_tied_bottleneck(cap, places, b)
    assert (cap["bottleneck"], cap["bottleneck_kind"]) == ("pE", "turnback")
    assert cap["trains_per_h"] == pytest.approx(b["trains_per_h"], rel=0.05)
