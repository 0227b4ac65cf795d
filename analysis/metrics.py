"""Station metrics from event tables: stops, headways and throughput.

Inputs are plain tables (pandas), so they work on any saved run folder and on hand-built events:

- stops: ``station, train, arrival, departure`` [s]
- passes: ``station, train, time`` [s] -- the front passing the platform's end (departure side)

Definitions (SI, seconds):
- headway_s: time between consecutive trains' fronts passing the same station's platform end;
- trains_per_h: ``3600 (n - 1) / (t_last - t_first)`` over the n passes at a station, the mean
  rate between the first and the last train (the saturation rate when the line is saturated);
- convoys_per_h: the same over the first train of each convoy.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

STATION_COLUMNS = ["station", "train", "convoy", "arrival", "departure", "dwell"]
HEADWAY_COLUMNS = ["station", "train", "predecessor", "headway_s"]


def station_table(stops: pd.DataFrame, convoy_of: dict[str, str]) -> pd.DataFrame:
    df = stops.copy()
    df["convoy"] = [convoy_of.get(t, t) for t in df["train"]]
    df["dwell"] = df["departure"] - df["arrival"]
    # A train may come to rest twice on one platform (behind its predecessor, then at the stop
    # point): its dwell there is the longest stop.
    df = df.sort_values("dwell", kind="stable").drop_duplicates(["station", "train"], keep="last")
    return df.sort_values(["arrival", "train"], kind="stable")[STATION_COLUMNS].reset_index(
        drop=True
    )


def headway_table(passes: pd.DataFrame) -> pd.DataFrame:
    """One row per pass that has a predecessor at the same station."""
    rows = []
    for station, g in passes.sort_values("time", kind="stable").groupby("station", sort=False):
        trains, times = g["train"].tolist(), g["time"].to_numpy()
        for i in range(1, len(g)):
            rows.append((station, trains[i], trains[i - 1], float(times[i] - times[i - 1])))
    return pd.DataFrame(rows, columns=HEADWAY_COLUMNS)


def rate_per_h(times) -> float:
    """3600 (n - 1) / span [1/h]; NaN with fewer than two events."""
    times = np.sort(np.asarray(times, dtype=float))
    if len(times) < 2 or times[-1] <= times[0]:
        return float("nan")
    return 3600.0 * (len(times) - 1) / (times[-1] - times[0])


def station_summary(
    passes: pd.DataFrame, convoy_of: dict[str, str], station_order: list[str] | None = None
) -> list[dict]:
    """Per station: trains_per_h, convoys_per_h, min_headway_s, mean_headway_s."""
    headways = headway_table(passes)
    order = list(station_order) if station_order else sorted(passes["station"].unique())
    out = []
    for station in order:
        p = passes[passes["station"] == station].sort_values("time")
        h = headways.loc[headways["station"] == station, "headway_s"]
        convoy_first = (
            p.assign(convoy=[convoy_of.get(t, t) for t in p["train"]])
            .groupby("convoy")["time"]
            .min()
        )
        out.append(
            {
                "station": station,
                "trains_per_h": _finite(rate_per_h(p["time"])),
                "convoys_per_h": _finite(rate_per_h(convoy_first.to_numpy())),
                "min_headway_s": _finite(h.min() if len(h) else float("nan")),
                "mean_headway_s": _finite(h.mean() if len(h) else float("nan")),
                "trains": int(len(p)),
            }
        )
    return out


def _finite(x) -> float | None:
    """JSON has no NaN: missing values become null."""
    x = float(x)
    return x if np.isfinite(x) else None
