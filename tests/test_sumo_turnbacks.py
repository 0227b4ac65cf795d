"""Two-direction lines whose trains turn back in a pocket beyond each terminal
(``tools/make_two_way.py``), under ``coupling.turnback = "train"``: each follower is released
before its predecessor's reversal, every train turns back on its own under the line's
signals, and the convoy couples again after it. Real SUMO (libsumo), one child interpreter
per run.

Without the release (the mutant ``reversal-not-released``) the follower reads its reversed
predecessor 718 m further on, runs into the pocket behind it, and the two meet head-on: 2
collisions, RBD margin -320 m, then a deadlock (measured on the line below)."""

from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd
from conftest import run_python_json

ROOT = Path(__file__).resolve().parents[1]

CHILD = """
import json, sys
from vc_traci.config import load_scenario
from vc_traci.sumo.runner import run_scenario
folder, out, vc, loss = sys.argv[1:5]
options = None
if loss == "loss":  # every packet delayed up to 1 s, 10 % lost
    from vc_traci.control.channel import RandomDelays
    options = {"delay_model": RandomDelays(1.0, 0.1, seed=5)}
r = run_scenario(load_scenario(folder), out, vc=vc == "vc", progress=False, round_csv=False,
                 output_format="csv", listener_options=options)
print(json.dumps(r.summary))
"""


def _line(tmp_path, name: str, **options) -> Path:
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        from make_two_way import write_two_way
    finally:
        sys.path.remove(str(ROOT / "tools"))
    return write_two_way(tmp_path / name, **options)


def _run(folder, out, vc=True, loss=False) -> dict:
    return run_python_json(
        CHILD, folder, out, "vc" if vc else "novc", "loss" if loss else "none", cwd=ROOT
    )


def _before_pockets(folder: Path) -> set[str]:
    """The edges from which trains run into a pocket (pE, pW), from the routes."""
    import xml.etree.ElementTree as ET

    edges = next(ET.parse(folder / "line.rou.xml").getroot().iter("route")).get("edges").split()
    return {a for a, b in zip(edges[:-1], edges[1:], strict=True) if b in ("pE", "pW")}


def _rates(summary) -> dict[str, float]:
    return {st["station"]: st["trains_per_h"] for st in summary["stations"]}


def _assert_safe(s: dict) -> None:
    assert s["collisions"] == 0 and s["true_gap_overlaps"] == 0, s
    assert s["min_rbd_margin_m"] >= -0.01
    assert s["ended"] == "no_vehicles", s["deadlock"]
    assert s["follower_eb_steps"] == 0 and s["sumo_emergency_braking_warnings"] == 0


def test_static_convoys_turn_back_train_by_train_and_form_again(tmp_path):
    """Convoys of 3, 2 and 1 trains, two round trips (three turnbacks a train but the last):
    18 reversals; each of the 3 followers released before each of its predecessor's 3
    reversals and coupled again behind the same train after it; both directions' platforms
    see every train twice, at SUMO's own rates."""
    folder = _line(tmp_path, "line", groups=(3, 2, 1), trips=2)
    s = _run(folder, tmp_path / "vc")
    alone = _run(folder, tmp_path / "alone", vc=False)
    _assert_safe(s)
    t = s["turnbacks"]
    assert (t["reversals"], t["follower_reversals"], t["releases"], t["recoupled"]) == (18, 9, 9, 9)
    # Each pocket rated as a place of the line: every train through it once a round trip.
    assert {p["turnback"] for p in t["places"]} == {"pE", "pW"}
    turns = pd.read_csv(tmp_path / "vc" / "turnbacks.csv").groupby("turnback").size()
    assert (turns["pE"], turns["pW"]) == (12, 6)
    assert s["line_capacity"]["bottleneck_kind"] in ("station", "turnback")
    events = pd.read_csv(tmp_path / "vc" / "couplings.csv")
    for _, g in events.groupby("follower"):
        # released, formed again behind the same predecessor, three times, in that order
        assert list(g["event"]) == ["decoupling", "coupling"] * 3, g
        assert g["predecessor"].nunique() == 1
        released = g[g["event"] == "decoupling"]
        assert (released["reason"] == "predecessor turns back ahead").all()
        # released on the track before the pocket, never in it
        assert set(released["edge"]) <= _before_pockets(folder), released
    assert len(s["stations"]) == 10  # 5 platforms each way
    passes = pd.read_csv(tmp_path / "vc" / "passes.csv").groupby("station").size()
    assert len(passes) == 10 and (passes == 12).all(), passes  # 6 trains, twice
    vc_rates, sumo_rates = _rates(s), _rates(alone)
    assert vc_rates.keys() == sumo_rates.keys()
    for sid, rate in vc_rates.items():
        assert abs(rate - sumo_rates[sid]) <= 1.0, (sid, rate, sumo_rates[sid])
    # Re-formed, a convoy runs as one again: 10-18 s apart within it (it closes up after
    # each turnback). Turned back train by train and not formed again, it ran ~100 s apart.
    hw = pd.read_csv(tmp_path / "vc" / "headways.csv")
    within = hw[hw["kind"] == "within"].groupby("station")["headway_s"].max()
    assert within.max() < 30.0, within


def test_a_follower_behind_a_predecessor_that_has_reversed_is_released_at_once(tmp_path):
    """Dynamic coupling, four trains, a long crossover: a follower dwelling at its own stop
    falls ~600 m behind, and its predecessor reverses before the follower reaches its
    release point. From then the predecessor is coming back: the follower is released at
    once, in the step it reversed. (Before, its release point was forgotten when the
    predecessor coupled again: it followed into the pocket, stood at the buffer, and the run
    deadlocked.)"""
    folder = _line(
        tmp_path, "line", stations=3, pocket_m=150.0, groups=(4,), headway_s=200.0,
        trips=2, dynamic=True, crossover_m=430.0,
    )  # fmt: skip
    s = _run(folder, tmp_path / "vc")
    _assert_safe(s)
    traj = pd.read_csv(tmp_path / "vc" / "trajectory.csv")
    assert not traj[traj["gap"].notna() & traj["edge"].isin(["pE", "pW"])].size
    events = pd.read_csv(tmp_path / "vc" / "couplings.csv")
    reversed_at = pd.read_csv(tmp_path / "vc" / "turnbacks.csv")
    late = [
        r.follower
        for r in events[events["reason"] == "predecessor turns back ahead"].itertuples()
        if (
            (reversed_at["train"] == r.predecessor)
            & reversed_at["time"].between(r.time - 0.5, r.time)
        ).any()
    ]
    assert late, "the case did not arise: no follower released after its predecessor reversed"


def test_dynamic_coupling_couples_again_after_every_turnback(tmp_path):
    """Dynamic coupling on a longer line: trains that meet couple, are released before the
    pocket, and couple again on the way back."""
    folder = _line(tmp_path, "line", stations=6, groups=(2, 2), trips=1, dynamic=True)
    s = _run(folder, tmp_path / "vc")
    _assert_safe(s)
    t = s["turnbacks"]
    assert t["releases"] >= 2 and t["recoupled"] == t["releases"], t


def test_turnbacks_with_every_packet_late_or_lost(tmp_path):
    """Every T2T packet delayed up to 1 s and 10 % lost, through the releases and the new
    couplings."""
    folder = _line(tmp_path, "line", groups=(3,), trips=2, headway_s=300.0)
    s = _run(folder, tmp_path / "vc", loss=True)
    _assert_safe(s)
    t = s["turnbacks"]
    assert (t["reversals"], t["follower_reversals"], t["releases"], t["recoupled"]) == (9, 6, 6, 6)


def test_a_follower_never_follows_into_the_pocket(tmp_path):
    """While its predecessor runs into the pocket and reverses there, the follower is
    SUMO's: no trajectory sample of it as a follower (a gap to a predecessor) is on a pocket's
    inbound edge; it was a follower on both main tracks."""
    folder = _line(tmp_path, "line", groups=(2,), trips=1)
    _assert_safe(_run(folder, tmp_path / "vc"))
    traj = pd.read_csv(tmp_path / "vc" / "trajectory.csv")
    coupled = traj[(traj["train"] == "c00.1") & traj["gap"].notna()]
    assert not coupled["edge"].isin(["pE", "pW"]).any()  # (out of it, -pE, it may be)
    assert coupled["edge"].str.startswith("e").any() and coupled["edge"].str.startswith("w").any()


def test_the_flagship_runs_both_ways_at_its_timetable(tmp_path):
    """sumo_scenarios/metro_line: 9 convoys of 3, two round trips, a pocket at each end. Every
    platform of both directions at the timetable's 36 trains/h (whole convoy cycles: 36.0 to
    36.5), every train turned back 3 times, every follower released before each of its
    predecessor's reversals and formed again after it."""
    s = _run(ROOT / "sumo_scenarios" / "metro_line", tmp_path / "vc")
    _assert_safe(s)
    t = s["turnbacks"]
    assert (t["reversals"], t["follower_reversals"], t["releases"], t["recoupled"]) == (
        81,
        54,
        54,
        54,
    )
    # Each pocket is busy about a third of the time (a train every 100 s, ~33 s in it).
    for place in t["places"]:
        assert 0.2 < place["occupancy"] < 0.5 and 20.0 < place["mean_occupied_s"] < 50.0, place
    rates = _rates(s)
    assert len(rates) == 24 and {sid[-1] for sid in rates} == {"E", "W"}
    assert all(35.5 <= r <= 37.0 for r in rates.values()), rates


def test_compare_refuses_a_line_that_turns_back(tmp_path, capsys):
    """The capacity method saturates a line run one way: a route that reverses is refused in
    one line naming the vehicle and its turnbacks, before any run, and nothing is written."""
    from vc_traci.cli import main

    out = tmp_path / "cmp"
    assert main(["compare", "sumo_scenarios/metro_line", "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "vehicle['c00.0']" in err and "turns back (on pE, pW)" in err
    assert not (out / "comparison.csv").exists()
