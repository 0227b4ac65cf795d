"""Right of way at a junction no signal protects (``tools/make_merge.py``): a static convoy on
the minor branch B races a SUMO-driven train X on the major branch A to the priority node M.

SUMO alone collides there at most timings (its rail junction logic lets long trains reach the
junction too late to stop). Under VC no collision involves a follower: followers give way to
X at the stop line while X approaches or still occupies the junction. What is left are the
collisions between the two SUMO-driven trains (the convoy's leader and X), the same as SUMO
alone has. Real SUMO (libsumo), one child interpreter per run."""

from __future__ import annotations

import filecmp
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from conftest import run_python_json

ROOT = Path(__file__).resolve().parents[1]
FOLLOWERS = {"B1", "B2", "A1", "A2"}

CHILD = """
import json, sys
from vc_traci.config import load_scenario
from vc_traci.sumo.runner import run_scenario
folder, out, vc, path, loss = sys.argv[1:6]
fast = path == "fast"
options = {"io": "getters" if fast else "subscriptions", "compiled": fast,
           "resend_every_step": not fast}
if loss == "loss":  # every packet delayed up to 1 s, 10 % lost
    from vc_traci.control.channel import RandomDelays
    options["delay_model"] = RandomDelays(1.0, 0.1, seed=7)
r = run_scenario(load_scenario(folder), out, vc=vc == "vc", progress=False, round_csv=False,
                 output_format="csv", listener_options=options)
print(json.dumps(r.summary))
"""


def _merge(tmp_path, x_depart_s, **options):
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        from make_merge import write_merge
    finally:
        sys.path.remove(str(ROOT / "tools"))
    return write_merge(tmp_path / f"merge_{x_depart_s:g}", x_depart_s=x_depart_s, **options)


def _collisions(out: Path) -> list[tuple[str, str]]:
    root = ET.parse(out / "sumo" / "collisions.xml").getroot()
    return [(c.get("collider"), c.get("victim")) for c in root.iter("collision")]


def _run(folder, out, vc=True, path="fast", loss=False):
    args = (folder, out, "vc" if vc else "novc", path, "loss" if loss else "none")
    return run_python_json(CHILD, *args, cwd=ROOT)


@pytest.mark.parametrize("x_depart_s", [4.0, 10.0, 14.0])
def test_no_collision_involves_a_follower_at_an_unsignalled_merge(tmp_path, x_depart_s):
    """x = 4 s: X meets the convoy's leader B0 (SUMO's collision, under VC and alone);
    10 s: SUMO alone lets B1 into X; 14 s: X reaches M just as B1 would (B1 gives way)."""
    folder = _merge(tmp_path, x_depart_s)
    s = _run(folder, tmp_path / "vc")
    alone = _run(folder, tmp_path / "alone", vc=False)
    with_vc, without = _collisions(tmp_path / "vc"), _collisions(tmp_path / "alone")
    assert not [c for c in with_vc if FOLLOWERS & set(c)], with_vc
    # Nothing new: every collision under VC is one SUMO alone has between its own trains.
    assert set(with_vc) <= set(without), (with_vc, without)
    assert s["collisions"] == len(with_vc) and alone["collisions"] == len(without)
    assert s["follower_eb_steps"] == 0 and s["junction_commits"] == 0
    assert s["ended"] == "no_vehicles"
    if x_depart_s >= 10.0:
        assert not with_vc and [c for c in without if "B1" in c], without


@pytest.mark.parametrize(
    ("x_depart_s", "delay_s", "loss"),
    [(-8.0, 1.0, False), (-2.0, 0.0, False), (8.0, 0.0, False), (-4.0, 0.0, True)],
    ids=["B_late", "tie", "A_late", "lossy"],
)
def test_convoys_racing_from_both_branches_with_delays(tmp_path, x_depart_s, delay_s, loss):
    """A convoy on each branch, every T2T link delayed (1 s), or every packet delayed up to
    1 s and 10 % lost, or neither. SUMO alone collides at each of these timings (its own
    trains, some 1-3 times); under VC only the two SUMO-driven leaders A0 and B0 may still
    meet (at a tie), never a follower."""
    folder = _merge(tmp_path, x_depart_s, a_convoy=True, delay_s=delay_s)
    s = _run(folder, tmp_path / "vc", loss=loss)
    _run(folder, tmp_path / "alone", vc=False)
    with_vc, without = _collisions(tmp_path / "vc"), _collisions(tmp_path / "alone")
    assert without, "no race: SUMO alone had no collision"
    assert all(set(c) == {"A0", "B0"} for c in with_vc), with_vc
    assert s["min_rbd_margin_m"] >= -0.01
    assert s["junction_commits"] == 0 and s["follower_eb_steps"] == 0
    assert s["ended"] == "no_vehicles"


def test_giving_way_runs_the_same_on_the_fast_and_reference_paths(tmp_path):
    """The junction rule in the fused step and in the numpy reference path: the same run."""
    folder = _merge(tmp_path, 14.0)
    fast, ref = _run(folder, tmp_path / "fast"), _run(folder, tmp_path / "ref", path="ref")
    for name in ("trajectory.csv", "stations.csv", "passes.csv", "couplings.csv"):
        assert filecmp.cmp(tmp_path / "fast" / name, tmp_path / "ref" / name, shallow=False)
    for key in ("collisions", "min_rbd_margin_m", "junction_commits", "follower_eb_steps"):
        assert fast[key] == ref[key], key
    assert fast["perf"]["fused_steps"] > 1000


CIRCUIT_CHILD = """
import json, sys
from vc_traci.config import load_scenario
from vc_traci.control.channel import RandomDelays
from vc_traci.sumo.runner import run_scenario
folder, out, delays = sys.argv[1], sys.argv[2], float(sys.argv[3])
options = {"delay_model": RandomDelays(delays, 0.1, seed=3)} if delays else None
r = run_scenario(load_scenario(folder), out, progress=False, listener_options=options)
print(json.dumps(r.summary))
"""


@pytest.mark.parametrize(("seed", "delay_s"), [(1, 0.0), (3, 1.0)])
def test_a_circuit_whose_merges_no_signal_protects_runs_safely_to_its_end(tmp_path, seed, delay_s):
    """The circuit (three entry branches, a rerouter, laps) with its merge junctions as
    ``priority`` nodes, dynamic coupling; the second run with every packet delayed up to 1 s
    and 10 % lost. A follower on a branch must give way to the loop's trains, but not to one
    held at a red short of the merge while the follower is inside a block through it: SUMO
    keeps that red until the follower is through (before that rule, seed 1 deadlocked at
    2,268 s, the branch's followers waiting for loop trains that waited for them)."""
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        from make_circuit import write_circuit
    finally:
        sys.path.pop(0)
    folder = write_circuit(tmp_path / "c", n_trains=30, seed=seed, unsignalled_merges=True)
    toml = folder / "vc.toml"
    text = toml.read_text()
    toml.write_text(text[: text.index("[convoys]")] + '[coupling]\nmode = "dynamic"\n')
    s = run_python_json(CIRCUIT_CHILD, folder, tmp_path / "out", delay_s, cwd=tmp_path)
    assert s["ended"] == "no_vehicles", s["deadlock"]
    assert s["collisions"] == 0 and s["true_gap_overlaps"] == 0, s
    assert s["min_rbd_margin_m"] >= -0.01 and s["couplings"] >= 20, s
