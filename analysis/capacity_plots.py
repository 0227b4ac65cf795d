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

MODE_COLOURS = {
    "fixed_block": "tab:grey",
    "moving_block": "tab:blue",
    "virtual_coupling": "tab:red",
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


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    atomic.save_figure(path, fig)
    plt.close(fig)
    return path


def plot_throughput(stations: pd.DataFrame, path: Path, title: str) -> Path:
    """Trains/h at every station, one bar per mode; a rate from too few passes is an empty
    hatched bar, the theory a black tick on each bar."""
    modes = list(dict.fromkeys(stations["mode"]))
    order = list(dict.fromkeys(stations["station"]))
    fig, ax = plt.subplots(figsize=(11, 4.8))
    width = 0.8 / max(len(modes), 1)
    x = np.arange(len(order))
    for k, mode in enumerate(modes):
        g = stations[stations["mode"] == mode].set_index("station").reindex(order)
        xs = x - 0.4 + width * (k + 0.5)
        rate = g["trains_per_h"].to_numpy(float)
        ok = g["reliable"].fillna(False).to_numpy(bool)
        colour = MODE_COLOURS.get(mode, f"C{k}")
        ax.bar(xs[ok], rate[ok], width, color=colour, label=mode)
        if (~ok).any():
            ax.bar(
                xs[~ok],
                np.nan_to_num(rate[~ok]),
                width,
                fill=False,
                hatch="//",
                edgecolor=colour,
                label=f"{mode} (few passes, not a result)",
            )
        if "theory_trains_per_h" in g:
            ax.scatter(xs, g["theory_trains_per_h"], marker="_", s=120, color="black", zorder=3)
    ax.scatter([], [], marker="_", s=120, color="black", label="theory")
    ax.set_xticks(x, order, rotation=90 if len(order) > 12 else 0)
    ax.set(xlabel="station (or turnback: its pocket)", ylabel="throughput [trains/h]", title=title)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    return _save(fig, path)


def curve_table(table: pd.DataFrame) -> pd.DataFrame:
    """Capacity curve rows: bottleneck trains/h per (platforms, mode, convoy size); an
    independent-train mode measured at one size only is the same at every size."""
    sizes = sorted(table["convoy_size"].unique())
    rows = []
    for (rule, mode), g in table.groupby(["platforms", "mode"], sort=False):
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
            label=f"{mode}, {rule} platforms",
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
        st = st.drop_duplicates(["mode", "station"])
        paths.append(
            plot_throughput(
                st,
                out_dir / f"throughput_{rule}.png",
                f"Saturated throughput per station, {rule}-long platforms (convoy size {first})",
            )
        )
        for mode in table.loc[table["platforms"] == rule, "mode"].unique():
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
