"""The fast SUMO path (plain getters, the compiled step, setSpeed only on change) against the
reference (subscriptions, the numpy step, setSpeed every step): the same run, every output
identical, on real SUMO. Each run is a child process (libsumo: one simulation per process)."""

from __future__ import annotations

import filecmp
import sys
from pathlib import Path

import pytest
from conftest import run_python_json

from vc_traci.control import kernel

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.skipif(not kernel.AVAILABLE, reason="numba not installed")

CHILD = """
import dataclasses, json, sys
from vc_traci.config import load_scenario
from vc_traci.sumo.runner import run_scenario
folder, out, end, io, compiled = sys.argv[1:6]
s = dataclasses.replace(load_scenario(folder), end_s=float(end))
r = run_scenario(s, out, progress=False, round_csv=False, output_format="csv",
                 listener_options={"io": io, "compiled": compiled == "1",
                                   "resend_every_step": compiled != "1"})
print(json.dumps(r.summary))
"""
TABLES = (
    "trajectory.csv", "stations.csv", "headways.csv", "passes.csv", "couplings.csv",
    "turnbacks.csv",
)  # fmt: skip
SAME = ("wall_s", "realtime_factor", "provenance", "perf")


def _run(folder, out, end_s, io, compiled):
    return run_python_json(CHILD, folder, out, end_s, io, int(compiled), cwd=ROOT)


def _assert_same(tmp_path, folder, end_s):
    fast = _run(folder, tmp_path / "fast", end_s, "getters", True)
    ref = _run(folder, tmp_path / "ref", end_s, "subscriptions", False)
    for name in TABLES:
        a, b = tmp_path / "fast" / name, tmp_path / "ref" / name
        assert b.is_file(), name  # the CSV tables, compared byte for byte
        assert filecmp.cmp(a, b, shallow=False), name
    for key in ref:
        if key not in SAME:
            assert fast[key] == ref[key], key
    return fast


def test_metro_line_fast_path_is_the_reference(tmp_path):
    """Through the delay episode (950-1020 s: the channel's queue) and the convoys' stops."""
    s = _assert_same(tmp_path, ROOT / "sumo_scenarios" / "metro_line_one_way", 1100.0)
    assert s["collisions"] == 0 and s["perf"]["follower_steps"] > 40_000
    assert s["perf"]["fused_steps"] > 1000  # the fused step ran, and gave the same run


def test_dynamic_circuit_fast_path_is_the_reference(tmp_path):
    """Merges, reroutes, couplings and releases (circuit seed 10 with dynamic coupling: it
    hands steps back for both reasons; seed 2 no longer has implausible packets since each
    stop is planned at its own lap's call)."""
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        from make_circuit import write_circuit
    finally:
        sys.path.remove(str(ROOT / "tools"))
    folder = write_circuit(tmp_path / "circuit", n_trains=30, seed=10)
    text = (folder / "vc.toml").read_text()
    (folder / "vc.toml").write_text(
        text[: text.index("[convoys]")] + '[coupling]\nmode = "dynamic"\n'
    )
    s = _assert_same(tmp_path, folder, 1500.0)
    assert s["couplings"] > 10 and s["decouplings"] > 0
    # The fused step handed steps back to the general path half-way, for both reasons, and
    # the run is still the reference's.
    assert s["perf"]["fused_steps"] > 1000
    assert min(s["perf"]["fused_handed_back"].values()) > 0, s["perf"]["fused_handed_back"]


ACCEL_CHILD = """
import json, sys
import libsumo
from vc_traci.config import load_scenario
from vc_traci.sumo.connection import ensure_sumo_home, sumo_binary
from vc_traci.sumo import readings
from vc_traci.sumo.plugin import VirtualCouplingListener
ensure_sumo_home()
folder = sys.argv[1]
libsumo.start([sumo_binary(), "-c", folder + "/metro.sumocfg", "--no-step-log", "true",
               "--time-to-teleport", "-1"])
readings.FEW_ROWS = 0  # computed for every vehicle, however few
vc = VirtualCouplingListener(libsumo, load_scenario(folder))
libsumo.addStepListener(vc)
compared = differ = computed = 0
while libsumo.simulation.getTime() < 900:
    libsumo.simulationStep()
    computed += vc.readings.speed_prev is not None
    ours = vc.accel.tolist()
    sumo = [libsumo.vehicle.getAcceleration(v) for v in vc.ids]
    compared += len(sumo)
    differ += sum(a != b for a, b in zip(ours, sumo))
libsumo.close()
print(json.dumps({"compared": compared, "differ": differ, "computed_steps": computed}))
"""


def test_accelerations_from_speeds_are_sumos_bit_for_bit(tmp_path):
    """The getter path computes each vehicle's acceleration as (v - v_before) / dt instead of
    asking SUMO: on metro_line_one_way (departures, stops, convoys) it equals getAcceleration
    exactly."""
    r = run_python_json(ACCEL_CHILD, ROOT / "sumo_scenarios" / "metro_line_one_way", cwd=tmp_path)
    assert r["computed_steps"] > 8000 and r["compared"] > 50000
    assert r["differ"] == 0


PAIRS_CHILD = """
import dataclasses, json, sys
from vc_traci.config import load_scenario
from vc_traci.sumo import authority
from vc_traci.sumo.runner import run_scenario
folder, out, few = sys.argv[1:4]
authority.FEW_PAIRS = int(few)
s = dataclasses.replace(load_scenario(folder), end_s=1200.0)
r = run_scenario(s, out, progress=False, round_csv=False, output_format="csv")
print(json.dumps(r.summary))
"""


def test_signal_states_by_arrays_and_by_loop_give_the_same_run(tmp_path):
    """The listener reads which signal pairs are red with a Python loop for a few pairs and with
    array lookups for many (FEW_PAIRS); forced either way, metro_line_one_way's run is the same."""
    summaries = {}
    for few in (0, 10**9):
        summaries[few] = run_python_json(
            PAIRS_CHILD,
            ROOT / "sumo_scenarios" / "metro_line_one_way",
            tmp_path / str(few),
            few,
            cwd=ROOT,
        )
    for name in TABLES:
        assert filecmp.cmp(tmp_path / "0" / name, tmp_path / str(10**9) / name, shallow=False)
    assert summaries[0]["min_rbd_margin_m"] == summaries[10**9]["min_rbd_margin_m"]
