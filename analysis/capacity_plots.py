"""Capacity figures of a ``compare`` folder: throughput per station and mode (one figure per
platform rule), the capacity curve over convoy sizes, and a train graph per run."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from vc_traci import atomic  # noqa: E402

from .metrics import series_name  # noqa: E402

MODE_COLOURS = {
    "fixed_block": "tab:grey",
    "moving_block": "tab:blue",
    "virtual_coupling": "tab:red",
    "virtual_coupling_over_moving_block": "tab:purple",
}
SERIES_LABELS = {
    "fixed_block": "fixed block",
    "moving_block": "moving block",
    "virtual_coupling": "VC over fixed block",
    "virtual_coupling_over_moving_block": "VC over moving block",
}
RULE_STYLES = {"train": "-", "convoy": "-."}
CURVE_COLUMNS = [
    "platforms",
    "mode",
    "convoy_size",
    "trains_per_h",
    "theory_trains_per_h",
    "passes",
    "reliable",
]


def with_series(table: pd.DataFrame) -> pd.DataFrame:
    """The table with a ``series`` column (:func:`analysis.metrics.series_name`); a table of
    an earlier comparison (no ``signalling``) ran VC over fixed block."""
    signalling = (
        table["signalling"] if "signalling" in table else pd.Series("fixed_block", table.index)
    )
    names = [series_name(m, s) for m, s in zip(table["mode"], signalling, strict=True)]
    return table.assign(series=names)


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    atomic.save_figure(path, fig)
    plt.close(fig)
    return path


def plot_throughput(
    stations: pd.DataFrame, path: Path, title: str, capacity: dict | None = None
) -> Path:
    """Trains/h at every station, one bar per mode; a rate from too few passes is an empty
    hatched bar, the theory a black tick on each bar. ``capacity`` (series -> (bottleneck,
    trains/h)): each mode's line capacity a dashed line in its colour, its bottleneck's bar
    outlined (every other station's bar is what passes there, not a capacity)."""
    stations = with_series(stations)
    capacity = capacity or {}
    modes = list(dict.fromkeys(stations["series"]))
    order = list(dict.fromkeys(stations["station"]))
    fig, ax = plt.subplots(figsize=(11, 4.8))
    width = 0.8 / max(len(modes), 1)
    x = np.arange(len(order))
    for k, mode in enumerate(modes):
        g = stations[stations["series"] == mode].set_index("station").reindex(order)
        xs = x - 0.4 + width * (k + 0.5)
        rate = g["trains_per_h"].to_numpy(float)
        ok = g["reliable"].fillna(False).to_numpy(bool)
        colour = MODE_COLOURS.get(mode, f"C{k}")
        ax.bar(xs[ok], rate[ok], width, color=colour, label=SERIES_LABELS.get(mode, mode))
        if (~ok).any():
            ax.bar(
                xs[~ok],
                np.nan_to_num(rate[~ok]),
                width,
                fill=False,
                hatch="//",
                edgecolor=colour,
                label=f"{SERIES_LABELS.get(mode, mode)} (few passes, not a result)",
            )
        if "theory_trains_per_h" in g:
            ax.scatter(xs, g["theory_trains_per_h"], marker="_", s=120, color="black", zorder=3)
        if mode in capacity and capacity[mode][1] == capacity[mode][1]:
            place, rate = capacity[mode]
            ax.axhline(rate, color=colour, linestyle="--", linewidth=1.2, zorder=1)
            if place in order:
                j = order.index(place)
                ax.bar(xs[j], rate, width, fill=False, edgecolor="black", linewidth=2, zorder=4)
    ax.scatter([], [], marker="_", s=120, color="black", label="theory")
    if capacity:
        ax.plot([], [], "k--", linewidth=1.2, label="line capacity (the mode's colour)")
    ax.set_xticks(x, order, rotation=90 if len(order) > 12 else 0)
    ax.set(xlabel="station (or turnback: its pocket)", ylabel="throughput [trains/h]", title=title)
    ax.grid(axis="y", alpha=0.3)
    handles, _ = ax.get_legend_handles_labels()
    if capacity:
        from matplotlib.patches import Patch

        handles.append(Patch(fill=False, edgecolor="black", linewidth=2, label="bottleneck"))
    ax.legend(handles=handles, fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return _save(fig, path)


def curve_table(table: pd.DataFrame) -> pd.DataFrame:
    """Capacity curve rows: bottleneck trains/h per (platforms, mode, convoy size); an
    independent-train mode measured at one size only is the same at every size."""
    sizes = sorted(table["convoy_size"].unique())
    rows = []
    for (rule, mode), g in with_series(table).groupby(["platforms", "series"], sort=False):
        g = g.set_index("convoy_size")
        for size in sizes:
            r = g.loc[size] if size in g.index else (g.iloc[0] if len(g) == 1 else None)
            if r is None:
                continue
            rows.append(
                {
                    "platforms": rule,
                    "mode": mode,
                    "convoy_size": size,
                    **{c: r[c] for c in CURVE_COLUMNS[3:]},
                }
            )
    return pd.DataFrame(rows, columns=CURVE_COLUMNS)


def plot_capacity_curve(curve: pd.DataFrame, path: Path, title: str = "") -> Path:
    """Bottleneck trains/h against convoy size: VC for each platform rule, fixed and moving
    block as reference lines, the theory dashed."""
    fig, ax = plt.subplots(figsize=(8, 5))
    for (rule, mode), g in curve.groupby(["platforms", "mode"], sort=False):
        g = g.sort_values("convoy_size")
        colour = MODE_COLOURS.get(mode, "k")
        style = RULE_STYLES.get(rule, "-")
        ok = g["reliable"].astype(bool).to_numpy()
        ax.plot(
            g["convoy_size"],
            g["trains_per_h"].where(ok),
            style,
            color=colour,
            marker="o" if mode == "virtual_coupling" else None,
            label=f"{SERIES_LABELS.get(mode, mode)}, {rule} platforms",
        )
        # Theory dashed with crosses: it often lies on the simulated line.
        ax.plot(
            g["convoy_size"],
            g["theory_trains_per_h"],
            "--",
            color=colour,
            alpha=0.7,
            linewidth=1,
            marker="x",
            markersize=7,
        )
    ax.plot([], [], "--", color="k", alpha=0.7, linewidth=1, marker="x", label="theory")
    ax.set(
        xlabel="convoy size [trains]",
        ylabel="bottleneck throughput [trains/h]",
        title=title or "Line capacity against convoy size",
    )
    ax.set_xticks(sorted(curve["convoy_size"].unique()))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path)


def plot_train_graph(run_dir: Path, path: Path, title: str = "") -> Path | None:
    """The run's train graph (:func:`analysis.run_plots.plot_train_graph`)."""
    from .run_plots import plot_train_graph as train_graph

    return train_graph(run_dir, path, title)


def plot_comparison(out_dir: str | Path) -> list[Path]:
    """Figures for a ``compare`` output folder (comparison.csv, stations_by_mode.csv and one
    folder per run)."""
    out_dir = Path(out_dir)
    table = pd.read_csv(out_dir / "comparison.csv")
    stations = pd.read_csv(out_dir / "stations_by_mode.csv")
    paths = []
    first = int(table["convoy_size"].iloc[0])
    for rule in table["platforms"].unique():
        st = stations[
            (stations["platforms"] == rule)
            & ((stations["convoy_size"] == first) | (stations["mode"] != "virtual_coupling"))
        ]
        st = with_series(st).drop_duplicates(["series", "station"])
        rows = with_series(table[table["platforms"] == rule])
        rows = rows[(rows["convoy_size"] == first) | (rows["mode"] != "virtual_coupling")]
        capacity = {
            r["series"]: (
                r.get("bottleneck"),
                float(r["trains_per_h"]),
            )
            for r in rows.to_dict("records")
            if r.get("trains_per_h") == r.get("trains_per_h") and r.get("trains_per_h")
        }
        paths.append(
            plot_throughput(
                st,
                out_dir / f"throughput_{rule}.png",
                f"Saturated throughput per station, {rule}-long platforms (convoy size {first})",
                capacity,
            )
        )
        for mode in with_series(table).loc[table["platforms"] == rule, "series"].unique():
            run = out_dir / rule / mode / f"size{first}"
            p = plot_train_graph(
                run, out_dir / f"train_graph_{rule}_{mode}.png", f"({mode}, {rule} platforms)"
            )
            if p:
                paths.append(p)
    if table["convoy_size"].nunique() > 1:
        curve = curve_table(table)
        atomic.write_csv(out_dir / "capacity_curve.csv", curve)
        paths.append(plot_capacity_curve(curve, out_dir / "capacity_curve.png"))
    return paths
