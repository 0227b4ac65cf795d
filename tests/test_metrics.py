"""Station metrics on hand-built event tables."""

import math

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
    hw = metrics.headway_table(PASSES)
    assert hw.to_dict("records") == [
        {"station": "A", "train": "t2", "predecessor": "t1", "headway_s": 60.0},
        {"station": "A", "train": "t3", "predecessor": "t2", "headway_s": 120.0},
        {"station": "B", "train": "t2", "predecessor": "t1", "headway_s": 30.0},
    ]


def test_station_summary_rates_and_headways():
    s = {r["station"]: r for r in metrics.station_summary(PASSES, CONVOY, ["A", "B"])}
    assert s["A"]["trains_per_h"] == pytest.approx(3600 * 2 / 180)
    assert s["A"]["convoys_per_h"] == pytest.approx(3600 * 1 / 180)
    assert s["A"]["min_headway_s"] == 60.0 and s["A"]["mean_headway_s"] == 90.0
    assert s["B"]["trains_per_h"] == pytest.approx(3600 / 30)
    assert s["B"]["convoys_per_h"] is None  # one convoy: no rate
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
