"""Station metrics from event tables: stops, headways and throughput.

Inputs are plain tables (pandas), so they work on any saved run folder and on hand-built events:

- stops: ``station, train, arrival, departure`` [s]
- passes: ``station, train, time`` [s] -- the front passing the platform's end (departure side),
  optionally ``convoy``: the convoy of that pass (dynamic coupling: convoys change during a run;
  :func:`convoy_labels`), which then replaces the ``convoy_of`` mapping

Definitions (SI, seconds):

- headway_s: time between consecutive trains' fronts passing the same station's platform end.
  ``kind`` splits them: ``within`` (two trains of one convoy) and ``between`` (the last train
  of one convoy to the first of the next). The *convoy headway* is leader to leader.
- Measurement window: rates count passes in ``[warmup_s, end_s]`` only, cut to whole convoy
  cycles: from the first convoy leader passing at or after ``warmup_s`` to the last convoy
  leader passing at or before ``end_s``. The counted passes are the trains of the convoys whose
  leader passed in ``[start, end)``, so every cycle is counted once with all its trains:

      trains_per_h = 3600 * passes / window_s,   convoys_per_h = 3600 * convoys / window_s

  For independent trains (every train its own convoy) this is ``3600 (n - 1) / (t_n - t_1)``.
  The old estimator ``3600 (n - 1) / (t_last - t_first)`` over all trains is biased for convoy
  traffic: it spans k cycles but counts the k n_c - 1 intervals of k convoys of n_c trains
  (metro_line_one_way: 38.0 trains/h for a timetable of 36). A rate from fewer than ``min_passes``
  passes is flagged (``reliable`` false): it is reported but not plotted as a bar.
- Line capacity: the bottleneck station's rate, i.e. the lowest trains_per_h among the
  reliable stations (:func:`line_capacity`).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

STATION_COLUMNS = ["station", "train", "convoy", "arrival", "departure", "dwell"]
HEADWAY_COLUMNS = ["station", "train", "predecessor", "headway_s", "kind"]
MIN_PASSES = 10  # fewer passes than this in the window: the rate is flagged, not plotted


def with_convoy_and_dwell(stops: pd.DataFrame, convoy_of: dict[str, str]) -> pd.DataFrame:
    """Stops (station, train, arrival, departure) with each train's ``convoy`` (its own id
    when in none) and its ``dwell`` [s]: the columns stations.csv adds."""
    df = stops.copy()
    df["convoy"] = [convoy_of.get(t, t) for t in df["train"]]
    df["dwell"] = df["departure"] - df["arrival"]
    return df


def headway_kind(convoy: str, previous_convoy: str) -> str:
    """``within`` a convoy when two consecutive passes are of one convoy, else ``between``."""
    return "within" if convoy == previous_convoy else "between"


def station_table(stops: pd.DataFrame, convoy_of: dict[str, str]) -> pd.DataFrame:
    df = with_convoy_and_dwell(stops, convoy_of)
    # A train may come to rest twice on one platform (behind its predecessor, then at the stop
    # point): its dwell there is the longest stop. Consecutive stops of one train at one station
    # are one call; a route that comes back to a station (a loop) calls there again.
    df = df.sort_values(["train", "arrival"], kind="stable")
    new_call = (df["train"] != df["train"].shift()) | (df["station"] != df["station"].shift())
    df["call"] = new_call.cumsum()
    df = df.sort_values("dwell", kind="stable").drop_duplicates("call", keep="last")
    return df.sort_values(["arrival", "train"], kind="stable")[STATION_COLUMNS].reset_index(
        drop=True
    )


def headway_table(passes: pd.DataFrame, convoy_of: dict[str, str] | None = None) -> pd.DataFrame:
    """One row per pass that has a predecessor at the same station; ``kind`` is ``within``
    when both trains belong to one convoy, else ``between``."""
    convoy_of = convoy_of or {}
    rows = []
    for station, g in passes.sort_values("time", kind="stable").groupby("station", sort=False):
        trains, times = g["train"].tolist(), g["time"].to_numpy()
        labels = (
            g["convoy"].tolist() if "convoy" in g.columns else [convoy_of.get(t, t) for t in trains]
        )
        for i in range(1, len(g)):
            rows.append(
                (
                    station,
                    trains[i],
                    trains[i - 1],
                    float(times[i] - times[i - 1]),
                    headway_kind(labels[i], labels[i - 1]),
                )
            )
    return pd.DataFrame(rows, columns=HEADWAY_COLUMNS)


def convoy_labels(passes: pd.DataFrame, events: pd.DataFrame) -> list[str]:
    """The convoy of every pass of a run with dynamic coupling: its train's convoy leader at
    that moment (replaying the couplings and decouplings of ``couplings.csv``), labelled
    ``leader@time of the leader's latest pass at that station`` so that a leader passing
    again (a loop) starts a new convoy."""
    pred: dict[str, str] = {}
    ev = events.sort_values("time", kind="stable").to_dict("records")
    out, k = [], 0
    last_head_pass: dict[tuple[str, str], float] = {}
    for r in passes.sort_values("time", kind="stable").itertuples():
        while k < len(ev) and ev[k]["time"] <= r.time:
            e = ev[k]
            if e["event"] == "coupling":
                pred[e["follower"]] = e["predecessor"]
            else:
                pred.pop(e["follower"], None)
            k += 1
        head, seen = r.train, {r.train}
        while head in pred and pred[head] not in seen:
            head = pred[head]
            seen.add(head)
        if head == r.train:
            last_head_pass[(r.station, head)] = r.time
        out.append(f"{head}@{last_head_pass.get((r.station, head), r.time):.3f}")
    order = passes.sort_values("time", kind="stable").index
    labels = pd.Series(out, index=order)
    return labels.reindex(passes.index).tolist()


def rate_per_h(times) -> float:
    """3600 (n - 1) / span [1/h]; NaN with fewer than two events."""
    times = np.sort(np.asarray(times, dtype=float))
    if len(times) < 2 or times[-1] <= times[0]:
        return float("nan")
    return 3600.0 * (len(times) - 1) / (times[-1] - times[0])


def windowed_rates(
    times, convoys, warmup_s: float = 0.0, end_s: float = float("inf")
) -> dict[str, float]:
    """Trains/h and convoys/h of one station's passes in a window cut to whole convoy cycles.

    ``times`` [s] and ``convoys`` (the convoy of each pass) are parallel sequences. Returns
    ``trains_per_h, convoys_per_h, passes, convoys, window_start_s, window_end_s, window_s``
    (NaN rates and a zero window with fewer than two convoy leaders in the window).
    """
    df = pd.DataFrame({"time": np.asarray(times, dtype=float), "convoy": list(convoys)})
    first = df.groupby("convoy", sort=False)["time"].min().sort_values()
    leaders = first[(first >= warmup_s) & (first <= end_s)]
    out = {
        "trains_per_h": float("nan"),
        "convoys_per_h": float("nan"),
        "passes": 0,
        "convoys": 0,
        "window_start_s": float("nan"),
        "window_end_s": float("nan"),
        "window_s": 0.0,
    }
    if len(leaders) < 2 or leaders.iloc[-1] <= leaders.iloc[0]:
        return out
    start, end = float(leaders.iloc[0]), float(leaders.iloc[-1])
    counted = leaders.index[:-1]  # the convoys whose leader passed in [start, end)
    passes = int(df["convoy"].isin(counted).sum())
    window = end - start
    out.update(
        trains_per_h=3600.0 * passes / window,
        convoys_per_h=3600.0 * len(counted) / window,
        passes=passes,
        convoys=len(counted),
        window_start_s=start,
        window_end_s=end,
        window_s=window,
    )
    return out


def station_summary(
    passes: pd.DataFrame,
    convoy_of: dict[str, str],
    station_order: list[str] | None = None,
    warmup_s: float = 0.0,
    end_s: float = float("inf"),
    min_passes: int = MIN_PASSES,
) -> list[dict]:
    """Per station: windowed rates (:func:`windowed_rates`) with the passes and window that
    gave them, ``reliable`` (at least ``min_passes`` passes), and headways in the window:
    ``min_headway_s`` and ``mean_headway_s`` over all consecutive passes, split into
    ``mean_within_convoy_headway_s`` and ``mean_between_convoy_headway_s``, and the leader to
    leader ``mean_convoy_headway_s``."""
    headways = headway_table(passes, convoy_of)
    order = list(station_order) if station_order else sorted(passes["station"].unique())
    times_by_station = passes.groupby("station")
    hw_by_station = headways.groupby("station")
    out = []
    for station in order:
        p = (
            times_by_station.get_group(station)
            if station in times_by_station.groups
            else passes.iloc[:0]
        )
        labels = (
            p["convoy"].tolist()
            if "convoy" in p.columns
            else [convoy_of.get(t, t) for t in p["train"]]
        )
        # A convoy's visit: the n-th pass of each of its trains here is its n-th visit (a loop,
        # a repeat route or a flow passes a station once per lap). Each visit is one cycle.
        lap = p.sort_values("time", kind="stable").groupby("train").cumcount()
        convoys = [f"{c}\x00{n}" for c, n in zip(labels, lap.reindex(p.index), strict=True)]
        r = windowed_rates(p["time"], convoys, warmup_s, end_s)
        h = hw_by_station.get_group(station) if station in hw_by_station.groups else headways[:0]
        t_of = dict(zip(p["train"], p["time"], strict=True))
        # Headways whose later pass lies in the window (all of them without a window).
        lo = r["window_start_s"] if r["passes"] else warmup_s
        hi = r["window_end_s"] if r["passes"] else end_s
        t_h = h["train"].map(t_of)
        h = h[(t_h >= lo) & (t_h <= hi)]
        leaders = np.sort(pd.Series(p["time"].to_numpy()).groupby(convoys).min().to_numpy())
        leaders = leaders[(leaders >= lo) & (leaders <= hi)]
        out.append(
            {
                "station": station,
                "trains_per_h": _finite(r["trains_per_h"]),
                "convoys_per_h": _finite(r["convoys_per_h"]),
                "passes": r["passes"],
                "convoys": r["convoys"],
                "window_start_s": _finite(r["window_start_s"]),
                "window_s": r["window_s"],
                "reliable": bool(r["passes"] >= min_passes),
                "min_headway_s": _stat(h["headway_s"], np.min),
                "mean_headway_s": _stat(h["headway_s"]),
                "mean_within_convoy_headway_s": _stat(h.loc[h["kind"] == "within", "headway_s"]),
                "mean_between_convoy_headway_s": _stat(h.loc[h["kind"] == "between", "headway_s"]),
                "mean_convoy_headway_s": _stat(np.diff(leaders)),
                "trains": int(len(p)),
            }
        )
    return out


def planned_rate_per_h(departures_s) -> float | None:
    """The timetable's rate [trains/h]: the trains that depart before the last departure time,
    over the span of the departure times (a group departing together counts its trains);
    None for fewer than two departure times."""
    t = np.asarray([d for d in departures_s if d is not None and d == d], dtype=float)
    if len(t) == 0:
        return None
    t = np.round(t, 3)
    first, last = float(t.min()), float(t.max())
    if last <= first:
        return None
    return 3600.0 * float((t < last).sum()) / (last - first)


def series_name(mode: str, signalling: str) -> str:
    """A capacity run's name in tables and figures: ``fixed_block``, ``moving_block``, or
    ``virtual_coupling`` over fixed block (its name of old, so earlier comparisons read the
    same) and ``virtual_coupling_over_moving_block``."""
    if (
        mode != "virtual_coupling"
        or signalling in ("fixed_block", None, "")
        or signalling != signalling
    ):
        return mode
    return f"virtual_coupling_over_{signalling}"


def turnback_summary(
    reversals: pd.DataFrame,
    convoy_of: dict[str, str],
    warmup_s: float = 0.0,
    min_passes: int = MIN_PASSES,
) -> list[dict]:
    """Per turnback (the edge a train reversed on): each reversal a pass, rated as a station
    is (:func:`station_summary`), keyed ``turnback``."""
    out = station_summary(
        reversals.rename(columns={"turnback": "station"}),
        convoy_of,
        list(dict.fromkeys(reversals["turnback"])),
        warmup_s=warmup_s,
        min_passes=min_passes,
    )
    for tb in out:
        tb["turnback"] = tb.pop("station")
    return out


def line_capacity(
    stations: list[dict], turnbacks: list[dict] | None = None, saturated: bool = False
) -> dict:
    """The bottleneck: the place with the lowest trains_per_h among the reliable ones (all
    places with a rate when none is reliable; then ``reliable`` is false), over the stations
    and the turnbacks (each reversal a pass). ``bottleneck_kind`` says which it is; ``tied``
    lists every place whose rate is above the lowest by less than one pass in its window
    (3600 / window_s trains/h, the resolution of a count). On a tie a turnback comes first:
    every station after it inherits its rate. A line whose places all tie (more than one)
    runs at one rate end to end: the rate trains are put on it binds, its timetable or
    their insertion, not a place on it. Then ``bottleneck`` is None and ``bottleneck_kind``
    is ``"insertion"``; the rate is still the lowest measured. Not so in a ``saturated`` run
    (``compare``, sweeps): trains queue to enter, every place before the bottleneck runs at
    its rate too, and a place does bind, one the rates alone cannot name; the lowest-rated
    of the tied places is named (``compare.name_tied_bottleneck`` names the theory's)."""
    places = [dict(s, kind="station", place=s["station"]) for s in stations]
    places += [dict(t, kind="turnback", place=t["turnback"]) for t in turnbacks or []]
    rated = [s for s in places if s.get("trains_per_h") is not None]
    pool = [s for s in rated if s.get("reliable")] or rated
    if not pool:
        return {
            "bottleneck": None,
            "bottleneck_kind": None,
            "trains_per_h": None,
            "convoys_per_h": None,
            "passes": 0,
            "window_s": 0.0,
            "reliable": False,
            "tied": [],
        }
    low = min(s["trains_per_h"] for s in pool)
    tied = [s for s in pool if s["trains_per_h"] - low < 3600.0 / max(s["window_s"], 1e-9) - 1e-9]
    b = min(tied, key=lambda s: (s["kind"] != "turnback", s["trains_per_h"]))
    everywhere = not saturated and len(tied) > 1 and len(tied) == len(pool)
    return {
        "bottleneck": None if everywhere else b["place"],
        "bottleneck_kind": "insertion" if everywhere else b["kind"],
        "trains_per_h": b["trains_per_h"],
        "convoys_per_h": b["convoys_per_h"],
        "passes": b["passes"],
        "window_s": b["window_s"],
        "reliable": bool(b.get("reliable")),
        "tied": [s["place"] for s in tied],
    }


def warmup_from_passes(passes: pd.DataFrame, station_order: list[str], batch: int = 5) -> float:
    """Warm-up of a saturated run [s], detected at the last station, the last to settle.

    Not before its first pass (the line is first occupied end to end); after that, the
    start-up transient of its headways is cut by the MSER rule (White, 1997): with ``batch``
    means X_1..X_k of consecutive headways, the truncation d minimising
    sum_{i>d} (X_i - mean_d)^2 / (k - d)^2 over d <= k / 2. ``batch`` a multiple of the
    traffic's pattern (the convoy size) keeps a periodic steady state flat. 0 without passes.
    """
    if not station_order:
        return 0.0
    t = np.sort(passes.loc[passes["station"] == station_order[-1], "time"].to_numpy(float))
    if not len(t):
        return 0.0
    k = (len(t) - 1) // batch
    if k < 4:
        return float(t[0])
    means = np.diff(t)[: k * batch].reshape(k, batch).mean(axis=1)
    scores = [((means[d:] - means[d:].mean()) ** 2).sum() / (k - d) ** 2 for d in range(k // 2 + 1)]
    d = int(np.argmin(scores))
    return float(t[d * batch])


def _stat(values, how=np.mean) -> float | None:
    values = np.asarray(values, dtype=float)
    return _finite(how(values)) if values.size else None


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
