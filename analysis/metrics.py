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


def rbd_margins(
    trajectory: pd.DataFrame,
    predecessor_of: dict[str, str],
    service_brake_of: dict[str, float],
    emergency_brake_of: dict[str, float],
    length_of: dict[str, float],
    d0_m: float,
) -> pd.DataFrame:
    """True RBD margin d - d* (4)-(6) of every follower at every sampled time, recomputed from
    the trajectory's own positions and speeds (an independent check of a run's recorder).

    ``trajectory``: ``time, train, position, speed`` with positions along a common route [m].
    Returns ``time, train, predecessor, gap_m, safe_gap_m, margin_m`` for the rows where both
    the follower and its predecessor were sampled with finite states.
    """
    t = trajectory[["time", "train", "position", "speed"]]
    fol = t[t["train"].isin(predecessor_of.keys())].copy()
    fol["predecessor"] = fol["train"].map(predecessor_of)
    pred = t.rename(columns={"train": "predecessor", "position": "p_pos", "speed": "p_speed"})
    # Times are multiples of the step on both sides; round to join them exactly.
    fol["tkey"] = np.round(fol["time"].to_numpy() * 1e6).astype(np.int64)
    pred = pred.assign(tkey=np.round(pred["time"].to_numpy() * 1e6).astype(np.int64))
    m = fol.merge(pred.drop(columns="time"), on=["tkey", "predecessor"], how="inner")
    m = m[np.isfinite(m[["position", "speed", "p_pos", "p_speed"]].to_numpy()).all(axis=1)]
    sb = m["train"].map(service_brake_of).to_numpy(float)
    eb = m["predecessor"].map(emergency_brake_of).to_numpy(float)
    length = m["predecessor"].map(length_of).to_numpy(float)
    gap = m["p_pos"].to_numpy() - m["position"].to_numpy() - length  # (4)
    theta = m["speed"].to_numpy() ** 2 / (2 * sb) - m["p_speed"].to_numpy() ** 2 / (2 * eb)  # (6)
    safe = np.maximum(theta, 0.0) + d0_m  # (5)
    return pd.DataFrame(
        {
            "time": m["time"].to_numpy(),
            "train": m["train"].to_numpy(),
            "predecessor": m["predecessor"].to_numpy(),
            "gap_m": gap,
            "safe_gap_m": safe,
            "margin_m": gap - safe,
        }
    )
