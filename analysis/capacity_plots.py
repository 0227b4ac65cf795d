"""Capacity figures: throughput per mode and station, and a train graph (time-distance) per run."""

from __future__ import annotations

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
    """The run's train graph (:func:`analysis.run_plots.plot_train_graph`)."""
    from .run_plots import plot_train_graph as train_graph

    return train_graph(run_dir, path, title)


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
