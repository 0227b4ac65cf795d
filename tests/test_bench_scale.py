"""The scaled-scenario generator and the bench-scale command, with real libsumo (short runs)."""

import dataclasses
import json
import math
import subprocess
import sys

import pytest

from vc_traci.config import load_scenario
from vc_traci.studies.scaled import build_scaled_scenario
from vc_traci.sumo import connection, runner


@pytest.fixture(scope="module")
def scaled24(tmp_path_factory):
    return build_scaled_scenario(tmp_path_factory.mktemp("scaled") / "trains 24", 24, end_s=60.0)


def test_scaled_scenario_loads_with_prefixed_ids(scaled24):
    s = load_scenario(scaled24.folder)
    assert scaled24.copies == 2
    assert len(s.convoys) == len(s.vehicles) // 3 and all(len(c) == 3 for c in s.convoys)
    assert {v.split("_")[0] for v in s.vehicles} == {"L0", "L1"}
    assert s.controller.formulation == "discrete"  # the template's [controller]
    assert not s.delays  # the template's delay episode names one of its own trains


def test_scaled_scenario_starts_full_and_runs_with_vc(scaled24, tmp_path):
    s = load_scenario(scaled24.folder)
    api = connection.start(runner.sumo_args(s, tmp_path, ["--no-warnings", "true"]))
    try:
        api.simulationStep()
        on_network = api.vehicle.getIDCount()
    finally:
        api.close()
    assert 21 <= on_network <= 27  # steady state from t = 0, not an empty line filling up
    r = runner.run_scenario(
        dataclasses.replace(s, end_s=40.0), tmp_path / "vc", vc=True, progress=False
    )
    assert r.summary["collisions"] == 0
    assert r.summary["followers"] >= 14
    assert r.summary["perf"]["follower_steps"] > 0


def test_bench_scale_cli_json(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "vc_traci", "bench-scale", "--sizes", "12", "--sim-s", "30",
         "--repeats", "1", "--json"],
        capture_output=True, text=True, cwd=tmp_path, timeout=120,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    assert list(result) == ["12"]
    for key in ("bare", "floor", "no_vc", "vc"):
        assert isinstance(result["12"][key], float) and result["12"][key] > 0
    # A difference of two wall times: on a busy machine it can come out below 0.
    assert math.isfinite(result["12"]["us_per_follower_step"])
    assert result["12"]["collisions"] == 0
    # The replay of the VC run's commands ends where the VC run did (same odometers): the
    # floor is the same run without the reads and the controller.
    assert result["12"]["floor_exact"] is True
    assert "12 trains, repeat 1/1, vc" in proc.stderr


@pytest.mark.parametrize("sizes", [["0"], ["12", "x"]])
def test_bench_scale_bad_sizes(sizes):
    proc = subprocess.run(
        [sys.executable, "-m", "vc_traci", "bench-scale", "--sizes", *sizes],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "--sizes" in proc.stderr
