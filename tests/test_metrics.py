"""Station metrics on hand-built event tables."""

import math

import numpy as np
import pandas as pd
import pytest

from analysis import metrics

PASSES = pd.DataFrame(
    [
        ("A", "t1", 0.0),
        ("A", "t2", 60.0),
        ("A", "t3", 180.0),
        ("B", "t1", 100.0),
        ("B", "t2", 130.0),
    ],
    columns=["station", "train", "time"],
)
CONVOY = {"t1": "c1", "t2": "c1", "t3": "c2"}


def test_headways_are_consecutive_passes_per_station():
    hw = metrics.headway_table(PASSES, CONVOY)
    assert hw.to_dict("records") == [
        {"station": "A", "train": "t2", "predecessor": "t1", "headway_s": 60.0, "kind": "within"},
        {"station": "A", "train": "t3", "predecessor": "t2", "headway_s": 120.0, "kind": "between"},
        {"station": "B", "train": "t2", "predecessor": "t1", "headway_s": 30.0, "kind": "within"},
    ]
    # Without convoys every train is its own: every headway is between convoys.
    assert set(metrics.headway_table(PASSES)["kind"]) == {"between"}


def test_station_summary_rates_and_headways():
    s = {r["station"]: r for r in metrics.station_summary(PASSES, CONVOY, ["A", "B"])}
    # One whole cycle at A: convoy c1 (2 trains) from its leader at 0 to c2's leader at 180.
    assert s["A"]["trains_per_h"] == pytest.approx(3600 * 2 / 180)
    assert s["A"]["convoys_per_h"] == pytest.approx(3600 * 1 / 180)
    assert (s["A"]["passes"], s["A"]["convoys"], s["A"]["window_s"]) == (2, 1, 180.0)
    assert s["A"]["min_headway_s"] == 60.0 and s["A"]["mean_headway_s"] == 90.0
    assert s["A"]["mean_within_convoy_headway_s"] == 60.0
    assert s["A"]["mean_between_convoy_headway_s"] == 120.0
    assert s["A"]["mean_convoy_headway_s"] == 180.0
    assert s["B"]["trains_per_h"] is None  # one convoy: no whole cycle, no rate
    assert s["B"]["passes"] == 0 and not s["B"]["reliable"]
    assert [r["station"] for r in metrics.station_summary(PASSES, CONVOY, ["B", "A"])] == ["B", "A"]


def test_rate_needs_two_events():
    assert math.isnan(metrics.rate_per_h([5.0]))
    assert metrics.rate_per_h([0.0, 1800.0, 3600.0]) == pytest.approx(2.0)


def test_station_table_keeps_the_longest_stop_per_platform():
    stops = pd.DataFrame(
        [("A", "t2", 10.0, 20.0), ("A", "t2", 50.0, 80.0), ("A", "t1", 5.0, 35.0)],
        columns=["station", "train", "arrival", "departure"],
    )
    st = metrics.station_table(stops, CONVOY)
    assert list(st.columns) == metrics.STATION_COLUMNS
    assert st.to_dict("records") == [
        {
            "station": "A",
            "train": "t1",
            "convoy": "c1",
            "arrival": 5.0,
            "departure": 35.0,
            "dwell": 30.0,
        },
        {
            "station": "A",
            "train": "t2",
            "convoy": "c1",
            "arrival": 50.0,
            "departure": 80.0,
            "dwell": 30.0,
        },
    ]


def _timetable(n_convoys, size, period_s, within_s, offset_s=0.0):
    """Passes of a periodic convoy timetable at one station, and its convoy map."""
    rows, convoy_of = [], {}
    for c in range(n_convoys):
        for k in range(size):
            t = f"c{c}.{k}"
            convoy_of[t] = f"c{c}"
            rows.append(("S", t, offset_s + c * period_s + k * within_s))
    return pd.DataFrame(rows, columns=["station", "train", "time"]), convoy_of


def test_convoy_timetable_rate_is_the_timetabled_rate_not_the_biased_one():
    # metro_line_one_way's timetable: 12 convoys of 3 every 300 s, trains 8 s apart in a convoy.
    passes, convoy_of = _timetable(12, 3, 300.0, 8.0)
    (s,) = metrics.station_summary(passes, convoy_of, ["S"])
    assert s["trains_per_h"] == pytest.approx(36.0) and s["convoys_per_h"] == pytest.approx(12.0)
    assert s["passes"] == 33 and s["window_s"] == 3300.0 and s["reliable"]
    # The old estimator over all passes is biased upwards: 35 intervals in 3316 s.
    biased = metrics.rate_per_h(passes["time"])
    assert biased == pytest.approx(3600 * 35 / 3316) and biased > 37.9
    assert s["mean_within_convoy_headway_s"] == 8.0
    assert s["mean_between_convoy_headway_s"] == 284.0


def test_independent_trains_rate_is_unbiased_and_equals_the_span_rate():
    times = [0.0, 70.0, 150.0, 210.0, 300.0]
    passes = pd.DataFrame({"station": "S", "train": [f"t{i}" for i in range(5)], "time": times})
    (s,) = metrics.station_summary(passes, {}, ["S"], min_passes=3)
    assert s["trains_per_h"] == pytest.approx(metrics.rate_per_h(times)) == pytest.approx(48.0)
    assert s["passes"] == 4 and s["reliable"]


def test_window_drops_the_warm_up_and_the_end_and_cuts_to_whole_cycles():
    passes, convoy_of = _timetable(10, 2, 100.0, 10.0)
    # Warm-up 150 s: the first whole cycle starts with convoy c2 at 200 s; end at 820 s: the
    # last leader inside is c8 at 800 s, so cycles c2..c7 are counted (12 passes in 600 s).
    (s,) = metrics.station_summary(passes, convoy_of, ["S"], warmup_s=150.0, end_s=820.0)
    assert (s["window_start_s"], s["window_s"], s["passes"], s["convoys"]) == (200.0, 600.0, 12, 6)
    assert s["trains_per_h"] == pytest.approx(72.0) and s["convoys_per_h"] == pytest.approx(36.0)
    # A convoy whose leader passed before the warm-up is not counted even if its followers
    # pass after it.
    (s,) = metrics.station_summary(passes, convoy_of, ["S"], warmup_s=105.0)
    assert s["window_start_s"] == 200.0


def test_few_passes_are_flagged_and_the_bottleneck_skips_them():
    few, _ = _timetable(4, 1, 240.0, 0.0)  # 3 passes only, 15/h: slower, but not a result
    slow, _ = _timetable(13, 1, 120.0, 0.0)  # 12 passes, 30/h
    passes = pd.concat([few.assign(station="A"), slow.assign(station="B")])
    st = metrics.station_summary(passes, {}, ["A", "B"], min_passes=10)
    assert [s["reliable"] for s in st] == [False, True]
    cap = metrics.line_capacity(st)
    assert cap["bottleneck"] == "B" and cap["trains_per_h"] == pytest.approx(30.0)
    assert cap["reliable"] and cap["passes"] == 12
    # Nothing reliable: the lowest rate anyway, flagged.
    cap = metrics.line_capacity(metrics.station_summary(passes, {}, ["A", "B"], min_passes=50))
    assert cap["bottleneck"] == "A" and not cap["reliable"]
    assert metrics.line_capacity([])["bottleneck"] is None


def test_a_turnback_is_a_place_of_the_line_and_ties_are_named():
    """A turnback's reversals are its passes: slower than every station, it is the
    bottleneck (kind turnback); at the rate of the slowest station it ties with it and comes
    first (the stations after it inherit its rate). Every place at one rate: no place binds,
    the rate trains are put on the line does (``insertion``), and the tie lists them all."""
    fast, _ = _timetable(25, 1, 100.0, 0.0)  # 36/h
    slow, _ = _timetable(13, 1, 200.0, 0.0)  # 18/h
    stations = metrics.station_summary(
        pd.concat([fast.assign(station="A"), fast.assign(station="B")]), {}, ["A", "B"]
    )
    (pocket,) = metrics.station_summary(slow.assign(station="pE"), {}, ["pE"])
    pocket["turnback"] = pocket.pop("station")
    cap = metrics.line_capacity(stations, [pocket])
    assert (cap["bottleneck"], cap["bottleneck_kind"]) == ("pE", "turnback")
    assert cap["trains_per_h"] == pytest.approx(18.0) and cap["tied"] == ["pE"]
    # B as slow as the pocket: the two tie, the turnback is named.
    partly = metrics.station_summary(
        pd.concat([fast.assign(station="A"), slow.assign(station="B")]), {}, ["A", "B"]
    )
    cap = metrics.line_capacity(partly, [pocket])
    assert (cap["bottleneck"], cap["bottleneck_kind"]) == ("pE", "turnback")
    assert cap["tied"] == ["B", "pE"]
    (same,) = metrics.station_summary(fast.assign(station="pE"), {}, ["pE"])
    same["turnback"] = same.pop("station")
    for turnbacks, places in (([same], ["A", "B", "pE"]), (None, ["A", "B"])):
        cap = metrics.line_capacity(stations, turnbacks)
        assert (cap["bottleneck"], cap["bottleneck_kind"]) == (None, "insertion")
        assert cap["tied"] == places and cap["trains_per_h"] == pytest.approx(36.0)
    # Saturated (compare, sweeps), a tie everywhere still has a place that binds: the
    # turnback first, then the lowest rate.
    cap = metrics.line_capacity(stations, [same], saturated=True)
    assert (cap["bottleneck"], cap["bottleneck_kind"]) == ("pE", "turnback")
    cap = metrics.line_capacity(stations, saturated=True)
    assert (cap["bottleneck"], cap["bottleneck_kind"]) == ("A", "station")
    # One place alone is no tie.
    one = metrics.line_capacity(stations[:1])
    assert (one["bottleneck"], one["bottleneck_kind"]) == ("A", "station")


def test_warm_up_is_the_first_pass_at_the_last_station():
    passes = pd.DataFrame(
        [("A", "t1", 10.0), ("B", "t1", 500.0), ("B", "t2", 600.0), ("A", "t2", 90.0)],
        columns=["station", "train", "time"],
    )
    assert metrics.warmup_from_passes(passes, ["A", "B"]) == 500.0
    assert metrics.warmup_from_passes(passes, ["A", "C"]) == 0.0


def test_warm_up_cuts_the_start_up_transient_of_the_last_station():
    # 10 slow headways (63 s) settling into a period-3 pattern (41.1, 18.9, 61.5 s) = 40.5 s
    # per train: the warm-up ends where the pattern starts, within one batch of 6.
    slow = [63.0] * 10
    pattern = [41.1, 18.9, 61.5] * 30
    t = np.concatenate([[500.0], 500.0 + np.cumsum(slow + pattern)])
    passes = pd.DataFrame({"station": "B", "train": [f"t{i}" for i in range(len(t))], "time": t})
    warm = metrics.warmup_from_passes(passes, ["A", "B"], batch=6)
    assert warm == t[12]  # the first whole batch of the pattern
    (s,) = metrics.station_summary(passes, {}, ["B"], warmup_s=warm)
    assert s["trains_per_h"] == pytest.approx(3600 * (len(t) - 13) / (t[-1] - t[12]))
    # The window ends inside a period of the pattern: within one headway of 40.5 s per train.
    assert s["trains_per_h"] == pytest.approx(3600 / 40.5, rel=1e-2)
    # Without the cut the transient biases the rate low.
    (s0,) = metrics.station_summary(passes, {}, ["B"], warmup_s=500.0)
    assert s0["trains_per_h"] < 0.97 * 3600 / 40.5
    # A steady series has no transient: the warm-up is its first pass.
    steady = passes.assign(time=500.0 + 40.0 * np.arange(len(t)))
    assert metrics.warmup_from_passes(steady, ["B"], batch=6) == 500.0


def test_station_table_counts_each_call_of_a_loop_route():
    """A train on a loop calls at A twice, with B between: two rows for A. Two stops in a
    row at one platform are one call (the longest stop)."""
    stops = pd.DataFrame(
        [
            ("A", "t1", 0.0, 30.0),
            ("B", "t1", 100.0, 125.0),
            ("A", "t1", 400.0, 405.0),
            ("A", "t1", 420.0, 450.0),
        ],
        columns=["station", "train", "arrival", "departure"],
    )
    st = metrics.station_table(stops, {})
    assert st[["station", "arrival", "dwell"]].values.tolist() == [
        ["A", 0.0, 30.0],
        ["B", 100.0, 25.0],
        ["A", 420.0, 30.0],
    ]


def test_a_convoy_on_a_loop_counts_every_lap_in_whole_cycles():
    """One static convoy of 3 lapping a ring every 600 s (trains 8 s apart): each lap is one
    cycle, 3 trains per 600 s = 18 trains/h and 6 convoys/h; not one cycle with every later
    lap counted inside it (no rate at all from one convoy before)."""
    rows = [("S", f"c.{k}", lap * 600.0 + 8.0 * k) for lap in range(6) for k in range(3)]
    passes = pd.DataFrame(rows, columns=["station", "train", "time"])
    (s,) = metrics.station_summary(passes, {f"c.{k}": "c" for k in range(3)}, ["S"])
    assert s["trains_per_h"] == pytest.approx(18.0) and s["convoys_per_h"] == pytest.approx(6.0)
    assert s["passes"] == 15 and s["convoys"] == 5 and s["window_s"] == 3000.0
    assert s["mean_convoy_headway_s"] == pytest.approx(600.0)


def test_independent_trains_on_a_loop_each_pass_counts():
    """Four trains (a flow) 132 s apart, each passing a ring's station every 528 s, 4 laps:
    every pass counts, 3600 / 132 trains/h, within 10 % of the passes over the window."""
    rows = [("S", f"f.{i}", lap * 528.0 + 132.0 * i) for lap in range(4) for i in range(4)]
    passes = pd.DataFrame(rows, columns=["station", "train", "time"])
    (s,) = metrics.station_summary(passes, {}, ["S"])
    assert s["trains_per_h"] == pytest.approx(3600.0 / 132.0)
    assert s["passes"] == 15 and s["window_s"] == pytest.approx(15 * 132.0)
