"""The y_line scenario (merge at J1, split at J2) and the circuit generator, on real SUMO.

libsumo runs one simulation per process, so each SUMO run is a child interpreter that calls
``vc_traci.sumo.runner.run_scenario`` and prints its summary as JSON.
"""

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from vc_traci.config import load_scenario
from vc_traci.outputs import read_table

ROOT = Path(__file__).resolve().parents[1]
Y_LINE = ROOT / "sumo_scenarios" / "y_line"

CHILD = """
import json, sys
from dataclasses import replace
from vc_traci.config import load_scenario
from vc_traci.sumo.runner import run_scenario
scenario = replace(load_scenario(sys.argv[1]), end_s=float(sys.argv[4]))
result = run_scenario(scenario, sys.argv[2], vc=sys.argv[3] == "vc", progress=False)
print(json.dumps(result.summary))
"""


def run_child(folder: Path, out: Path, vc: bool, end_s: float) -> dict:
    proc = subprocess.run(
        [sys.executable, "-c", CHILD, str(folder), str(out), "vc" if vc else "novc", str(end_s)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_y_line_loads():
    s = load_scenario(Y_LINE)
    assert [c for c in s.convoys if len(c) > 1] == [
        ("A00", "A01"),
        ("B02", "B03"),
        ("A05", "A06"),
        ("A10", "A11"),
        ("B11", "B12"),
        ("A15", "A16"),
    ]
    text = (Y_LINE / "y.rou.xml").read_text()
    assert text.count("<vehicle ") == 36
    for route in ("A_C", "A_D", "B_C", "B_D"):
        assert f'route="{route}"' in text


@pytest.fixture
def y_copy(tmp_path):
    dst = tmp_path / "y_line"
    shutil.copytree(Y_LINE, dst)
    return dst


@pytest.mark.parametrize("vc", [False, True])
def test_y_line_short_run_has_no_collision(y_copy, tmp_path, vc):
    """The first 900 s: the A00/A01 pair and B00 cross J1 and reach the split at J2; with VC
    the B trains couple behind A trains on the trunk (dynamic coupling) and B00, bound for D
    behind A01 bound for C, is released before J2."""
    s = run_child(y_copy, tmp_path / "out", vc, 5000.0 if vc else 900.0)
    assert s["collisions"] == 0
    if vc:  # the whole timetable
        assert s["ended"] == "no_vehicles"
        assert s["min_rbd_margin_m"] >= -0.01 and s["max_follower_overspeed_mps"] <= 1e-9
        assert s["couplings"] >= 10 and s["decouplings"] >= 5
        # Nobody is sent to the other far branch: a follower at rest at T4, 15 m before the
        # exit signal, when its leader passed J2 used to take its leader's route (a 30 m
        # release margin read as "cannot stop any more").
        events = read_table(tmp_path / "out", "couplings")
        assert "route_taken" not in set(events["event"])
        assert s["followers"] == 6 + s["couplings"]  # the static pairs and the coupled trains
        assert s["sumo_emergency_braking_warnings"] == 0
    else:
        assert s["followers"] == 0
    stations = {x["station"] for x in s["stations"]}
    assert {"A1", "B1", "T1", "T4", "C1"} <= stations
    log = (tmp_path / "out" / "sumo" / "sumo.log").read_text()
    assert "teleport" not in log.lower()
    if vc:
        _assert_coupled_trains_dwell_their_own_time(y_copy, tmp_path / "out")


def _scheduled_dwells(folder: Path) -> dict[tuple[str, str], float]:
    import xml.etree.ElementTree as ET

    root = ET.parse(folder / "y.rou.xml").getroot()
    return {
        (v.get("id"), st.get("busStop")): float(st.get("duration"))
        for v in root.iter("vehicle")
        for st in v.iter("stop")
    }


def _assert_coupled_trains_dwell_their_own_time(folder: Path, out: Path):
    """A train coupled dynamically keeps its own timetable: it dwells its own duration at
    every station even when its new leader arrived earlier and leaves first (it used to
    leave with the leader: B00 dwelt 9.3 s of its 40 s at T1)."""
    events = read_table(out, "couplings")
    coupled = set(events.loc[events["event"] == "coupling", "follower"])
    stops = read_table(out, "stations")
    scheduled = _scheduled_dwells(folder)
    # Every train called at every station of its own route.
    assert sorted(zip(stops["train"], stops["station"], strict=True)) == sorted(scheduled)
    checked = 0
    for row in stops.itertuples():
        if row.train in coupled:
            assert row.dwell >= scheduled[(row.train, row.station)] - 0.2, row
            checked += 1
    assert checked >= 5


def _circuit(tmp_path, seed: int):
    """A circuit of 30 trains written by tools/make_circuit.py."""
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        from make_circuit import write_circuit
    finally:
        sys.path.remove(str(ROOT / "tools"))
    return write_circuit(tmp_path / "circuit", n_trains=30, seed=seed)


def _dynamic_circuit(tmp_path, seed: int):
    """The circuit with ``[coupling] mode = "dynamic"`` instead of its static convoys."""
    folder = _circuit(tmp_path, seed)
    text = (folder / "vc.toml").read_text()
    (folder / "vc.toml").write_text(
        text[: text.index("[convoys]")] + '[coupling]\nmode = "dynamic"\n'
    )
    return folder


def test_circuit_generator_runs_600_s(tmp_path):
    folder = _circuit(tmp_path, seed=1)
    cfg = (folder / "circuit.sumocfg").read_text()
    assert "<end " not in cfg
    assert re.search(r"<routeProbReroute id=\"lap_more\"", (folder / "circuit.add.xml").read_text())
    load_scenario(folder)
    s = run_child(folder, tmp_path / "out", False, 600.0)
    assert s["collisions"] == 0
    assert s["sim_s"] >= 600.0 - 1e-6
    log = (tmp_path / "out" / "sumo" / "sumo.log").read_text()
    assert "teleport" not in log.lower()


def test_circuit_dynamic_follower_takes_the_predecessors_route_when_too_late_to_part(tmp_path):
    """A predecessor rerouted onto another path (the rerouter at X draws another lap) while
    its follower is too close to the next signal to stop at SB. Releasing it there made SUMO
    stop it at 14 m/s^2 and its own follower hit it (seed 4 before the fix: margin -44.5 m,
    1 collision); now it takes its predecessor's route through (seed 7: E1_07 at 752.1 s;
    seed 1 had one at 480.8 s until each stop was planned at its own lap's call)."""
    folder = _dynamic_circuit(tmp_path, seed=7)
    s = run_child(folder, tmp_path / "out", True, 800.0)
    assert s["collisions"] == 0 and s["min_rbd_margin_m"] >= -0.01
    events = read_table(tmp_path / "out", "couplings")
    assert "route_taken" in set(events["event"]) and s["couplings"] > 0


@pytest.mark.parametrize(
    ("seed", "end_s"),
    [
        # Seed 2: E1_13 coupled at the M3 merge behind E3_25, whose rear was still on the other
        # branch: SUMO's leader gap (to the junction) said 80 m, the RBD's gap in E1_13's
        # frame 3.6 m; the barrier then braked beyond SB (margin -7.9 m).
        (2, 1500.0),
        # Seed 13: E1_26 coupled behind E1_14 a lap ahead on the same looping route: in the
        # shared route frame the predecessor was 4,479 m ahead, so nothing bound the follower
        # and it ran into E1_14 at the merge (3 collisions).
        (13, 1600.0),
        # Seed 11: E3_29 coupled to E2_21, which E1_23 already followed: neither counted the
        # other as a rival at M3 and both passed its red (2 junction collisions). A train has
        # at most one follower.
        (11, 1700.0),
    ],
)
def test_circuit_dynamic_couplings_at_merges_and_across_laps(tmp_path, seed, end_s):
    folder = _dynamic_circuit(tmp_path, seed=seed)
    s = run_child(folder, tmp_path / "out", True, end_s)
    assert s["couplings"] > 10
    assert s["collisions"] == 0 and s["min_rbd_margin_m"] >= -0.01
    assert s["follower_eb_steps"] == 0 and s["sumo_emergency_braking_warnings"] == 0


def test_saturated_y_line_takes_turns_between_branches(tmp_path):
    """compare on a network whose branches merge: the saturated convoys alternate between the
    origins of the scenario's convoy routes (A and B), keep its dynamic coupling, and the
    capacity is measured on the stations both routes call at."""
    import xml.etree.ElementTree as ET

    from vc_traci.studies.capacity import common_stations, write_saturated_scenario

    scenario = load_scenario(Y_LINE)
    assert common_stations(scenario) == ["T1", "T2", "T3", "T4", "C1", "C2"]
    assert common_stations(load_scenario(ROOT / "sumo_scenarios" / "metro_line_one_way")) is None
    folder = write_saturated_scenario(scenario, tmp_path / "sat", "virtual_coupling", 4)
    root = ET.parse(folder / "saturated.rou.xml").getroot()
    routes = [v.get("route") for v in root.iter("vehicle")]
    assert routes == ["A_C", "A_C", "B_C", "B_C"] * 2
    sat = load_scenario(folder)
    assert sat.coupling.mode == "dynamic" and len(sat.convoys) == 4


def test_compare_of_a_scenario_without_convoys_is_a_clear_error(tmp_path):
    """Dynamic coupling alone names no convoy: compare has none to copy (was an IndexError)."""
    folder = tmp_path / "dyn"
    shutil.copytree(Y_LINE, folder)
    text = (folder / "vc.toml").read_text()
    (folder / "vc.toml").write_text(text[: text.index("[convoys]")])
    proc = subprocess.run(
        [sys.executable, "-m", "vc_traci", "compare", str(folder), "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
    )
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert "convoys" in proc.stderr and not (tmp_path / "o" / "comparison.csv").exists()
