"""Sweep figures: throughput against each swept parameter (mean over the others)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from vc_traci import atomic  # noqa: E402

PLOTTED = (
    "mode",
    "convoy_size",
    "tau_s",
    "d0_m",
    "eps_c_s",
    "headway_s",
    "station_policy",
    "signalling",
    "platforms",
)


def plot_sweep(out_dir: str | Path) -> list[Path]:
    out_dir = Path(out_dir)
    path = out_dir / "results.csv"
    if not path.is_file():
        return []
    df = pd.read_csv(path)
    paths = []
    for key in PLOTTED:
        if key not in df.columns or df[key].nunique() < 2:
            continue
        g = df.groupby(key)["trains_per_h"].agg(["mean", "min", "max"])
        fig, ax = plt.subplots(figsize=(6, 4))
        x = [str(i) for i in g.index]
        ax.plot(x, g["mean"], marker="o", label="mean over other parameters")
        ax.fill_between(x, g["min"], g["max"], alpha=0.2, label="min-max")
        ax.set(xlabel=key, ylabel="throughput [trains/h]", title=f"Throughput vs {key}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        p = out_dir / f"throughput_vs_{key}.png"
        atomic.save_figure(p, fig)
        plt.close(fig)
        paths.append(p)
    return paths
