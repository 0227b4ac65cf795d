"""Capacity figures: throughput per mode and station, and a train graph (time-distance) per run."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from vc_traci import atomic  # noqa: E402


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    atomic.save_figure(path, fig)
    plt.close(fig)
    return path


def plot_throughput(table: pd.DataFrame, path: Path) -> Path:
    """Trains/h at every station, one bar group per station, one bar per mode."""
    pivot = table.pivot_table(index="station", columns="mode", values="trains_per_h", sort=False)
    fig, ax = plt.subplots(figsize=(10, 4.5))
    pivot.plot.bar(ax=ax, width=0.8)
    ax.set(
        xlabel="station", ylabel="throughput [trains/h]", title="Saturated line throughput per mode"
    )
    ax.grid(axis="y", alpha=0.3)
    ax.legend(title="mode", fontsize=8)
    return _save(fig, path)


def plot_train_graph(run_dir: Path, path: Path, title: str = "") -> Path | None:
    """Distance along the line vs time for every train, stations as horizontal lines."""
    traj_file = run_dir / "trajectory.csv"
    if not traj_file.is_file():
        return None
    traj = pd.read_csv(traj_file, usecols=["time", "train", "position"])
    fig, ax = plt.subplots(figsize=(10, 6))
    for _, g in traj.groupby("train", sort=False):
        ax.plot(g["time"] / 60.0, g["position"] / 1000.0, lw=0.6)
    summary_file = run_dir / "summary.json"
    if summary_file.is_file():
        for st in json.loads(summary_file.read_text()).get("stations", []):
            if st.get("position_m") is not None:
                y = st["position_m"] / 1000.0
                ax.axhline(y, color="0.6", lw=0.5, ls=":")
                ax.text(0, y, st["station"], fontsize=7, va="bottom", color="0.3")
    ax.set(
        xlabel="time [min]",
        ylabel="distance along the line [km]",
        title=f"Train graph {title}".strip(),
    )
    ax.grid(alpha=0.2)
    return _save(fig, path)


def plot_comparison(out_dir: str | Path) -> list[Path]:
    """Figures for a ``compare`` output folder (comparison.csv and one folder per mode)."""
    out_dir = Path(out_dir)
    table = pd.read_csv(out_dir / "comparison.csv")
    paths = [plot_throughput(table, out_dir / "throughput.png")]
    for mode in table["mode"].unique():
        p = plot_train_graph(out_dir / mode, out_dir / f"train_graph_{mode}.png", f"({mode})")
        if p:
            paths.append(p)
    return paths
