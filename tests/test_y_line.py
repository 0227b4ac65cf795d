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
    s = run_child(y_copy, tmp_path / "out", vc, 900.0)
    assert s["collisions"] == 0
    if vc:
        assert s["min_rbd_margin_m"] >= -0.01 and s["max_follower_overspeed_mps"] <= 1e-9
        assert s["couplings"] >= 3 and s["decouplings"] >= 1
        assert s["followers"] == 6 + s["couplings"]  # the static pairs and the coupled trains
        assert s["sumo_emergency_braking_warnings"] == 0
    else:
        assert s["followers"] == 0
    stations = {x["station"] for x in s["stations"]}
    assert {"A1", "B1", "T1", "T4", "C1"} <= stations
    log = (tmp_path / "out" / "sumo" / "sumo.log").read_text()
    assert "teleport" not in log.lower()


def _circuit(tmp_path, seed: int):
    """A circuit of 30 trains written by tools/make_circuit.py."""
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        from make_circuit import write_circuit
    finally:
        sys.path.remove(str(ROOT / "tools"))
    return write_circuit(tmp_path / "circuit", n_trains=30, seed=seed)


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


def test_circuit_dynamic_seed_4_takes_the_predecessors_route_when_too_late_to_part(tmp_path):
    """Seed 4: a predecessor is rerouted onto another path while its follower is 13 m from a
    red signal at 14 m/s. Releasing it there made SUMO stop it at 14 m/s^2 and its own follower
    hit it (margin -44.5 m, 1 collision); now it takes its predecessor's route through."""
    folder = _circuit(tmp_path, seed=4)
    text = (folder / "vc.toml").read_text()
    (folder / "vc.toml").write_text(
        text[: text.index("[convoys]")] + '[coupling]\nmode = "dynamic"\n'
    )
    s = run_child(folder, tmp_path / "out", True, 1000.0)
    assert s["collisions"] == 0 and s["min_rbd_margin_m"] >= -0.01
    events = (tmp_path / "out" / "couplings.csv").read_text()
    assert "route_taken" in events and s["couplings"] > 0
