"""Sweep figures: bottleneck throughput against each swept parameter (mean over the others),
and the capacity curve (trains/h against convoy size per mode and platform rule) when the
sweep varies the convoy size."""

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
        if pd.api.types.is_numeric_dtype(g.index):
            # A number: a line over its values, the min-max band over the other parameters.
            x = g.index.to_numpy(float)
            ax.plot(x, g["mean"], marker="o", label="mean over other parameters")
            ax.fill_between(x, g["min"], g["max"], alpha=0.2, label="min-max")
        else:
            # A category (mode, policy, ...): a bar each, the min-max as an error bar.
            x = [str(i) for i in g.index]
            err = [g["mean"] - g["min"], g["max"] - g["mean"]]
            ax.bar(x, g["mean"], yerr=err, capsize=4, color="tab:blue", alpha=0.8)
            ax.bar([], [], color="tab:blue", alpha=0.8, label="mean over other parameters")
            ax.errorbar([], [], yerr=[], color="k", capsize=4, label="min-max")
        ax.set_ylim(bottom=0.0)
        ax.set(
            xlabel=key,
            ylabel="bottleneck throughput [trains/h]",
            title=f"Throughput vs {key}",
        )
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        p = out_dir / f"throughput_vs_{key}.png"
        atomic.save_figure(p, fig)
        plt.close(fig)
        paths.append(p)
    curve = curve_from_results(df)
    if curve is not None:
        from .capacity_plots import plot_capacity_curve

        atomic.write_csv(out_dir / "capacity_curve.csv", curve)
        paths.append(plot_capacity_curve(curve, out_dir / "capacity_curve.png"))
    return paths


def curve_from_results(df: pd.DataFrame) -> pd.DataFrame | None:
    """Capacity curve rows (:data:`analysis.capacity_plots.CURVE_COLUMNS`) from a sweep's
    results: means over the other parameters per (platforms, mode, convoy size); a point is
    reliable only if all its runs are. None unless convoy_size takes several values."""
    from .capacity_plots import CURVE_COLUMNS

    if "convoy_size" not in df.columns or df["convoy_size"].nunique() < 2:
        return None
    df = df.assign(
        mode=df["mode"] if "mode" in df.columns else "virtual_coupling",
        platforms=df["platforms"] if "platforms" in df.columns else "as_is",
    )
    g = df.groupby(["platforms", "mode", "convoy_size"], sort=False)
    curve = g.agg(
        trains_per_h=("trains_per_h", "mean"),
        theory_trains_per_h=("theory_trains_per_h", "mean"),
        passes=("passes", "min"),
        reliable=("reliable", "all"),
    ).reset_index()
    return curve[CURVE_COLUMNS]
