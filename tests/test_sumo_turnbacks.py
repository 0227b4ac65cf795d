"""Two-direction lines whose trains turn back in a pocket beyond each terminal
(``tools/make_two_way.py``). Under ``coupling.turnback = "train"`` each follower is released
before its predecessor's reversal, every train turns back on its own under the line's
signals, and the convoy couples again after it; under ``"convoy"`` the convoy runs into the
pocket as one and leaves it in reversed order. Real SUMO (libsumo), one child interpreter
per run.

Without the release (the mutant ``reversal-not-released``) the follower reads its reversed
predecessor 718 m further on, runs into the pocket behind it, and the two meet head-on: 2
collisions, RBD margin -320 m, then a deadlock (measured on the line below)."""

from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd
import pytest
from conftest import run_python_json

from vc_traci.sumo.holds import MIN_DWELL_SHARE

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
    # Below capacity every place runs at the timetable's rate: no place binds, the tie says so.
    cap = s["line_capacity"]
    assert (cap["bottleneck"], cap["bottleneck_kind"]) == (None, "insertion")
    platforms = {st["station"] for st in s["stations"]}
    assert platforms <= set(cap["tied"]) <= platforms | {"pE", "pW"}  # (of the reliable ones)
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


def test_dynamic_followers_with_their_own_dwells_keep_up_and_make_every_stop(tmp_path):
    """Dynamic coupling, four trains, a long crossover, followers keeping their own dwells.
    Here a follower once fell ~600 m behind: its stop plan mapped a station the route passes
    twice to its last call, so it dwelt where it should not and missed calls (43 of 48 stops
    made). Its predecessor then reversed before it reached its release point, its release
    point was forgotten, and it followed into the pocket: a deadlock. Each call is now planned
    at its own occurrence of the station: all 48 stops are made, no follower is ever coupled
    on a pocket track, and every release comes before the predecessor reverses. (A follower
    whose predecessor has reversed is still released at once: a guard this line no longer
    reaches.)"""
    folder = _line(
        tmp_path, "line", stations=3, pocket_m=150.0, groups=(4,), headway_s=200.0,
        trips=2, dynamic=True, crossover_m=430.0,
    )  # fmt: skip
    s = _run(folder, tmp_path / "vc")
    _assert_safe(s)
    traj = pd.read_csv(tmp_path / "vc" / "trajectory.csv")
    assert not traj[traj["gap"].notna() & traj["edge"].isin(["pE", "pW"])].size
    stops = pd.read_csv(tmp_path / "vc" / "stations.csv")
    assert (stops.groupby("train").size() == 12).all() and len(stops) == 48, stops
    assert s["turnbacks"]["releases"] == s["turnbacks"]["recoupled"] == 9, s["turnbacks"]


def test_dynamic_coupling_couples_again_after_every_turnback(tmp_path):
    """Dynamic coupling on a longer line: trains that meet couple, are released before the
    pocket, and couple again on the way back."""
    folder = _line(tmp_path, "line", stations=6, groups=(2, 2), trips=1, dynamic=True)
    s = _run(folder, tmp_path / "vc")
    _assert_safe(s)
    t = s["turnbacks"]
    assert t["releases"] >= 2 and t["recoupled"] == t["releases"], t


@pytest.mark.parametrize("policy", ["train", "convoy"])
def test_turnbacks_with_every_packet_late_or_lost(tmp_path, policy):
    """Every T2T packet delayed up to 1 s and 10 % lost, through the releases and the new
    couplings (``"train"``), or through the convoy's run in, wait and reversed re-forming
    (``"convoy"``)."""
    folder = _line(tmp_path, "line", groups=(3,), trips=2, headway_s=300.0, policy=policy)
    s = _run(folder, tmp_path / "vc", loss=True)
    _assert_safe(s)
    t = s["turnbacks"]
    counts = (t["reversals"], t["follower_reversals"], t["releases"], t["recoupled"])
    if policy == "train":
        assert counts == (9, 6, 6, 6), t
    else:
        assert counts == (9, 6, 0, 0) and (t["convoy_turnbacks"], t["reversed_couplings"]) == (
            3,
            6,
        ), t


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
    """sumo_scenarios/metro_line (``turnback = "convoy"``): 9 convoys of 3, two round trips,
    a pocket at each end. Every platform of both directions at the timetable's 36 trains/h
    (whole convoy cycles: 36.0 to 36.2), every train turned back 3 times, each convoy as one
    (27 turnbacks, 54 couplings in reversed order), and every timetabled stop made (1,296)."""
    s = _run(ROOT / "sumo_scenarios" / "metro_line", tmp_path / "vc")
    _assert_safe(s)
    t = s["turnbacks"]
    assert (t["reversals"], t["follower_reversals"], t["releases"]) == (81, 54, 0)
    assert (t["convoy_turnbacks"], t["reversed_couplings"]) == (27, 54)
    # Each pocket is busy about a third of the time: a convoy every 300 s, each train ~71 s
    # in it (the convoy stands there until its last train is in).
    for place in t["places"]:
        assert 0.2 < place["occupancy"] < 0.5 and 50.0 < place["mean_occupied_s"] < 90.0, place
    rates = _rates(s)
    assert len(rates) == 24 and {sid[-1] for sid in rates} == {"E", "W"}
    assert all(35.5 <= r <= 37.0 for r in rates.values()), rates
    stops = pd.read_csv(tmp_path / "vc" / "stations.csv")
    assert len(stops) == 27 * 48, stops.groupby("train").size()


def test_a_convoy_turns_back_as_one_in_a_pocket_that_holds_it(tmp_path):
    """``turnback = "convoy"``, convoys of 4, 3, 2 and 1, two round trips, a pocket just long
    enough for the 4 (4 x 100 m + 3 x (d0 + 1 m) + 1 m = 434 m; the generator's 450 m pocket
    is a 447 m track). Each convoy runs in as one, stands, and leaves in reversed order: the last
    train in leads out, each other couples behind the one that stood behind it. Every
    timetabled stop is made, and no platform runs slower than in SUMO's own run."""
    folder = _line(tmp_path, "line", groups=(4, 3, 2, 1), trips=2, headway_s=400.0,
                   policy="convoy")  # fmt: skip
    s = _run(folder, tmp_path / "vc")
    alone = _run(folder, tmp_path / "alone", vc=False)
    _assert_safe(s)
    t = s["turnbacks"]
    # 10 trains x 3 reversals; 3 multi-train convoys x 3 turnbacks; 6 followers x 3.
    assert (t["reversals"], t["convoy_turnbacks"], t["reversed_couplings"]) == (30, 9, 18)
    assert t["releases"] == 0
    events = pd.read_csv(tmp_path / "vc" / "couplings.csv")
    order = {c: [f"{c}.{k}" for k in range(n)] for c, n in (("c00", 4), ("c01", 3), ("c02", 2))}
    for convoy, trains in order.items():
        g = events[events["follower"].str.startswith(convoy + ".")]
        coupled = g[g["event"] == "coupling"]
        assert (coupled["reason"] == "convoy turned back as one").all(), g
        # Each turnback reverses the order: a predecessor -> follower chain, front first.
        for k, (_, turn) in enumerate(coupled.groupby(coupled["time"].round(-1))):
            chain = trains[::-1] if k % 2 == 0 else trains
            pairs = set(zip(turn["predecessor"], turn["follower"], strict=True))
            assert pairs == set(zip(chain[:-1], chain[1:], strict=True)), (convoy, turn)
    # Never both directions' trains on one pocket track in SUMO's wrong order: no deadlock,
    # and every stop of the timetable made, as SUMO alone makes them.
    stops = pd.read_csv(tmp_path / "vc" / "stations.csv")
    alone_stops = pd.read_csv(tmp_path / "alone" / "stations.csv")
    assert len(stops) == len(alone_stops) == 10 * 20, len(stops)
    # Never below SUMO's own rate by more than 1 train/h. Measured: VC 31.5-31.9 trains/h,
    # SUMO alone 30.1 on every platform: SUMO spreads each convoy over ~95 s a train, VC
    # runs it ~8 s apart, so the same 19 passes come in a window ~100 s shorter.
    vc_rates, sumo_rates = _rates(s), _rates(alone)
    for sid, rate in vc_rates.items():
        assert rate >= sumo_rates[sid] - 1.0, (sid, rate, sumo_rates[sid])


def _no_reversal_before_the_leaders_dwell_ends(run: Path, sizes: dict[str, int]) -> None:
    """Each convoy leader (SUMO drives it) makes each of its 3 terminal calls, 30 s; every
    train of its convoy reverses there, none before that dwell is over."""
    import xml.etree.ElementTree as ET

    dwells = [
        (st.get("id"), st.get("busStop"), float(st.get("started")), float(st.get("ended")))
        for st in ET.parse(run / "sumo" / "stops.xml").getroot()
        if st.get("busStop") in ("T_E", "T_W")
    ]
    reversals = pd.read_csv(run / "turnbacks.csv")
    assert len(dwells) == 3 * len(sizes), dwells
    for vid, stop, start, end in dwells:
        assert end - start == pytest.approx(30.0, abs=0.15), (vid, stop, start, end)
        group = vid.rpartition(".")[0]
        pocket = {"T_E": "pE", "T_W": "pW"}[stop]
        turn = reversals[
            reversals["train"].str.startswith(group + ".")
            & (reversals["turnback"] == pocket)
            & reversals["time"].between(start - 200.0, end + 200.0)
        ]
        assert len(turn) == sizes[group], (vid, turn)
        assert (turn["time"] >= end).all(), (vid, stop, end, turn)


@pytest.mark.parametrize("policy", ["convoy", "train"])
def test_a_platform_turnback_keeps_the_dwell_and_reverses_every_convoy(tmp_path, policy):
    """A platform turnback: each pocket is a terminal's platform too (``T_E``, ``T_W``), so a
    train dwells where it reverses. Convoys of 3, 2 and 1, two round trips. Under
    ``"convoy"`` the leader dwells at the platform and the convoy stands behind it; no train
    reverses before the leader's dwell is over, then the convoy leaves in reversed order.
    (Before: the last train in reversed at once and left, the leader's dwell was ended by
    the listener as if it were its waiting stop, and the leader then stood at that stop for
    good: a deadlock.) Under ``"train"`` each follower is released before each reversal and
    couples again after it; the convoy closes up at the first platform after the turnback,
    where its leader holds until the follower has made its own dwell there. (Before: a
    follower came out of the platform turnback one call behind its leader, dwelt as one with
    a leader that had left, and 18 of its 138 stops were not made; it coupled again only
    after the next turnback.) Every stop is made under both policies."""
    folder = _line(tmp_path, "line", groups=(3, 2, 1), headway_s=360.0, policy=policy,
                   terminal_platforms=True)  # fmt: skip
    s = _run(folder, tmp_path / "vc")
    alone = _run(folder, tmp_path / "alone", vc=False)
    _assert_safe(s)
    t = s["turnbacks"]
    assert t["reversals"] == 18
    if policy == "convoy":
        assert (t["convoy_turnbacks"], t["reversed_couplings"], t["releases"]) == (6, 9, 0)
        _no_reversal_before_the_leaders_dwell_ends(tmp_path / "vc", {"c00": 3, "c01": 2, "c02": 1})
    else:  # after every turnback, each follower formed again and closed up
        assert t["releases"] == t["recoupled"] == t["closed_up"] == 9
        # ... coupled again as it leaves the turnback, before its first call after it
        # (though its leader has made that call already)
        events = pd.read_csv(tmp_path / "vc" / "couplings.csv")
        formed = events[events["reason"] == "convoy formed again after the turnback"]
        assert set(formed["edge"]) == {"-pE", "-pW"}, formed
    stops = pd.read_csv(tmp_path / "vc" / "stations.csv")
    alone_stops = pd.read_csv(tmp_path / "alone" / "stations.csv")
    # SUMO alone makes every timetabled stop, the terminals' included (6 trains, 23 calls
    # each), and so does VC.
    assert len(alone_stops) == 138 and {"T_E", "T_W"} <= set(alone_stops["station"])
    assert len(stops) == len(alone_stops)
    vc_rates, sumo_rates = _rates(s), _rates(alone)
    if policy == "convoy":
        for sid, rate in vc_rates.items():
            assert abs(rate - sumo_rates[sid]) <= 1.0, (sid, rate, sumo_rates[sid])
    else:
        # Forming again costs time: the leader holds at the first platform after each
        # turnback for one turnback headway a follower (no layover in this timetable), so
        # the fleet circulates slower than SUMO alone's (measured: 20.2 against 21.2
        # trains/h, T_E 18.1; docs/coupling.md).
        assert t["leader_hold_s"] > 0
        # Closed up, a convoy calls as one: mid-line its trains are 3-17 s apart. (At the
        # first platform after a turnback they come in one turnback apart, and near the
        # terminals a follower may wait at a signal for a train turning back.)
        hw = pd.read_csv(tmp_path / "vc" / "headways.csv")
        within = hw[(hw["kind"] == "within") & hw["station"].str.match(r"S0[234]_")]
        assert within["headway_s"].max() < 30.0, within.sort_values("headway_s").tail()


def test_a_follower_held_back_at_a_platform_turnback_does_not_reverse_before_its_leader(
    tmp_path,
):
    """Every packet on c00.1 -> c00.2 3 s late from 450 s: c00.2 brakes and stands wholly in
    the pocket while c00.1 is still running in, its leader still dwelling at T_E. SUMO
    reverses any train standing there: it waits (found by a helper: c00.2 reversed at 456.7 s
    and left alone, the leader's dwell ending at 485.7 s)."""
    folder = _line(tmp_path, "line", groups=(3, 2, 1), headway_s=360.0, policy="convoy",
                   terminal_platforms=True, pocket_m=353.0)  # fmt: skip
    with (folder / "vc.toml").open("a") as fh:
        fh.write('\n[[t2t.delays]]\nfollower = "c00.2"\nstart_s = 450.0\ntau_s = 3.0\n'
                 "end_s = 1100.0\n")  # fmt: skip
    s = _run(folder, tmp_path / "vc")
    _assert_safe(s)
    assert s["turnbacks"]["convoy_turnbacks"] == 6
    _no_reversal_before_the_leaders_dwell_ends(tmp_path / "vc", {"c00": 3, "c01": 2, "c02": 1})


def test_a_convoy_waits_in_the_pocket_for_its_last_train_held_back_by_a_late_link(tmp_path):
    """``"convoy"``: every packet on c02.1 -> c02.2 1 s late (beyond tau_max) while the convoy
    of 3 runs to the east pocket. c02.2 falls ~340 m behind; c02.1 waits in the pocket (SUMO's,
    at a stop), and c02.2 must pass the pocket's red behind it as behind its own convoy. (With
    the waiting trains counted as outsiders, that red held c02.2 for good: a deadlock.)"""
    folder = _line(tmp_path, "line", policy="convoy")  # groups 1, 2, 3
    with (folder / "vc.toml").open("a") as fh:
        fh.write('\n[[t2t.delays]]\nfollower = "c02.2"\nstart_s = 1120.0\ntau_s = 1.0\n'
                 "end_s = 1200.0\n")  # fmt: skip
    s = _run(folder, tmp_path / "vc")
    assert s["collisions"] == 0 and s["min_rbd_margin_m"] >= -0.01
    assert s["ended"] == "no_vehicles", s["deadlock"]
    assert (s["turnbacks"]["convoy_turnbacks"], s["turnbacks"]["reversed_couplings"]) == (6, 9)
    assert len(pd.read_csv(tmp_path / "vc" / "stations.csv")) == 6 * 20


USER_LOOP = """
import json, sys
import libsumo as traci
import vc_traci
folder, out = sys.argv[1:3]
scenario = vc_traci.load_scenario(folder)
traci.start(["sumo", "-c", str(scenario.sumocfg), "--time-to-teleport", "-1", "--no-warnings",
             "--collision.action", "warn"])
vc = vc_traci.VirtualCouplingListener(traci, scenario)
traci.addStepListener(vc)
removed, collisions, t = None, 0, 0.0
while traci.simulation.getMinExpectedNumber() > 0 and t < 4000.0:
    traci.simulationStep()
    t = traci.simulation.getTime()
    collisions += traci.simulation.getCollidingVehiclesNumber()
    if removed is None and "c02.1" in vc.turnbacks.stood_behind:
        removed = t  # the middle train, the step it begins to wait; c02.2 still runs in
        traci.vehicle.remove("c02.1")
left = traci.vehicle.getIDCount()
traci.close()
print(json.dumps({"removed": removed, "collisions": collisions, "left": left, "t": t,
                  "turned": vc.turnbacks.convoys_turned}))
"""


def test_a_waiting_train_removed_by_the_users_loop_does_not_send_its_leader_out(tmp_path):
    """The user's loop removes the middle train of a convoy of 3 the step it begins to wait
    in the pocket, while the last train still runs in. The leader waits until that train has
    stood and reversed, then leads out: no collision, every train leaves. (Sent out at once,
    the reversed leader met the last train on the pocket track.)"""
    folder = _line(tmp_path, "line", policy="convoy")
    r = run_python_json(USER_LOOP, folder, tmp_path / "out", cwd=ROOT)
    assert r["removed"] is not None, r
    assert r["collisions"] == 0 and r["left"] == 0 and r["t"] < 4000.0, r


def test_a_pocket_exactly_as_long_as_the_load_check_asks_holds_the_convoy(tmp_path):
    """A convoy of 3 and a pocket track exactly as long as ``_check_pockets`` asks (3 x 100 m,
    d0 + STANDING_SLACK_M apart, POCKET_END_M short of the end: 323 m; the generator's track is
    2.75 m shorter than its ``pocket_m``). Accepted on load, so it must work: with a check of
    d0 apart, the last train stood 24 mm short of being wholly on the track, SUMO never
    reversed it, and the run deadlocked."""
    from vc_traci.config import POCKET_END_M, STANDING_SLACK_M

    need = 300.0 + 2 * (10.0 + STANDING_SLACK_M) + POCKET_END_M
    folder = _line(tmp_path, "line", groups=(3,), trips=1, pocket_m=need + 2.75, policy="convoy")
    s = _run(folder, tmp_path / "vc")
    _assert_safe(s)
    assert s["turnbacks"]["convoy_turnbacks"] == 1, s["turnbacks"]


def test_a_pocket_too_short_for_the_convoy_is_a_load_error(tmp_path, capsys):
    """``turnback = "convoy"`` with a convoy of 3 (323 m standing d0 + 1 m apart, 1 m short of
    the end) and a 300 m pocket: refused on load in one line naming the convoy, the track and
    both lengths, exit 2, nothing written."""
    from vc_traci.cli import main

    folder = _line(tmp_path, "line", groups=(3,), trips=1, pocket_m=300.0, policy="convoy")
    out = tmp_path / "out"
    assert main(["run", str(folder), "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0, err
    assert "convoys[0]" in err and "'c00.0', 'c00.1', 'c00.2'" in err, err
    assert "needs 323 m" in err and "'pE'" in err and "is 297.25 m" in err, err
    assert not out.exists() or not any(out.iterdir())


def test_a_follower_late_for_a_short_shared_dwell_is_waited_for(tmp_path):
    """Dwells of 5 s, convoys of 3: the third train comes to rest on the platform after its
    leader's own dwell is over. The leader waits for it, and every follower dwells at least
    half its own dwell from its own arrival (holds.MIN_DWELL_SHARE). (Before: it dwelt as
    one with a leader that had left and ran through the platform: 84 of 120 stops made,
    SUMO alone 120; found by a generated line.)"""
    folder = _line(tmp_path, "line", groups=(3, 3), headway_s=150.0, dwell_s=5.0)
    s = _run(folder, tmp_path / "vc")
    alone = _run(folder, tmp_path / "alone", vc=False)
    _assert_safe(s)
    stops = pd.read_csv(tmp_path / "vc" / "stations.csv")
    assert len(stops) == len(pd.read_csv(tmp_path / "alone" / "stations.csv")) == 120
    assert stops["dwell"].min() >= MIN_DWELL_SHARE * 5.0 - 0.2, stops.sort_values("dwell").head()
    assert alone["collisions"] == 0


def _both_platforms_at_once(run: Path, a: str, b: str) -> int:
    """How many dwells at platform ``a`` overlap in time with one at ``b``."""
    stops = pd.read_csv(run / "stations.csv")
    x, y = stops[stops["station"] == a], stops[stops["station"] == b]
    return int(
        (
            (x["arrival"].to_numpy()[:, None] < y["departure"].to_numpy()[None, :])
            & (y["arrival"].to_numpy()[None, :] < x["departure"].to_numpy()[:, None])
        ).sum()
    )


@pytest.mark.parametrize("dynamic", [False, True], ids=["static_convoy", "dynamic_train"])
def test_a_scissors_crossover_turns_trains_back_at_two_terminal_platforms(tmp_path, dynamic):
    """Each end: two terminal platform tracks beyond a scissors crossover, 300 s terminal
    dwells, groups of 2 every 200 s. Static convoys turn back as one (``"convoy"``), the
    groups using the two platforms in turn; under dynamic coupling (``"train"``) the trains
    of a group use them in turn. Both platforms are used at once, no train waits on the
    scissors (the way into a platform is set from the scissors' entry signal: a train that
    waited at the platform's own signal fouled the diamond, and a train crossing it ran into
    it), and every timetabled stop is made."""
    folder = _line(tmp_path, "line", groups=(2, 2, 2, 2), headway_s=200.0, scissors=True,
                   terminal_dwell_s=300.0, pocket_m=400.0, dynamic=dynamic,
                   policy="train" if dynamic else "convoy")  # fmt: skip
    s = _run(folder, tmp_path / "vc")
    _assert_safe(s)
    stops = pd.read_csv(tmp_path / "vc" / "stations.csv")
    assert len(stops) == 8 * 23  # 8 trains, 23 calls each
    assert {"T_E1", "T_E2", "T_W1", "T_W2"} <= set(stops["station"])
    assert _both_platforms_at_once(tmp_path / "vc", "T_E1", "T_E2") > 0
    t = s["turnbacks"]
    assert t["reversals"] == 24
    if dynamic:
        assert s["couplings"] > 0
    else:
        assert (t["convoy_turnbacks"], t["reversed_couplings"]) == (12, 12)


def test_a_follower_released_as_it_brakes_for_a_call_keeps_the_call(tmp_path):
    """Dynamic coupling, platform turnbacks, 200 s headways, 3 round trips: a follower is
    released for its predecessor's turnback while it brakes for S01_W on the stopping law's
    curve, its braking distance just that far from the stop point. It gets that call back
    as a SUMO stop. (Before: a call counted only beyond its braking distance plus 1 m, so it
    was dropped and SUMO ran the train through S01_W: 171 of 175 stops; found by a helper.)"""
    folder = _line(tmp_path, "line", groups=(2, 1, 2), headway_s=200.0, trips=3,
                   policy="train", dynamic=True, terminal_platforms=True,
                   pocket_m=243.0)  # fmt: skip
    s = _run(folder, tmp_path / "vc")
    _assert_safe(s)
    stops = pd.read_csv(tmp_path / "vc" / "stations.csv")
    assert len(stops) == 5 * 35  # 5 trains, 35 calls each
