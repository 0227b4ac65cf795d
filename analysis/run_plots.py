"""Figures of one ``run`` folder: train graph, followers' RBD margin, station throughput.

``python -m vc_traci run`` draws them at the end (``--no-plots`` skips), and
``python -m analysis DIR`` draws the same from the saved outputs.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from vc_traci import atomic  # noqa: E402

MAX_LEGEND = 24  # convoys named in a legend; more get one entry per colour cycle


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    atomic.save_figure(path, fig)
    plt.close(fig)
    return path


def _summary(run_dir: Path) -> dict:
    f = run_dir / "summary.json"
    return json.loads(f.read_text(encoding="utf-8")) if f.is_file() else {}


def _convoy_of(summary: dict) -> dict[str, str]:
    return {t: name for name, trains in summary.get("convoys", {}).items() for t in trains}


def _colours(n: int):
    """n distinct colours: tab20 (10 hues in two shades), then tab20b/tab20c."""
    base = [*plt.cm.tab20.colors, *plt.cm.tab20b.colors, *plt.cm.tab20c.colors]
    return [base[i % len(base)] for i in range(n)]


def plot_train_graph(
    run_dir: Path, path: Path | None = None, title: str = "", summary: dict | None = None
) -> Path | None:
    """Distance along the line [km] against time [min] for every train, coloured by convoy
    (a legend names them), stations as dotted lines."""
    traj_file = run_dir / "trajectory.csv"
    if not traj_file.is_file():
        return None
    traj = pd.read_csv(traj_file, usecols=["time", "train", "position"], dtype={"train": str})
    summary = summary if summary is not None else _summary(run_dir)
    convoy_of = _convoy_of(summary)
    traj["convoy"] = [convoy_of.get(t, t) for t in traj["train"]]
    convoys = list(dict.fromkeys(traj["convoy"]))
    colour = dict(zip(convoys, _colours(len(convoys)), strict=True))
    fig, ax = plt.subplots(figsize=(11, 6.5))
    labelled = set()
    for (convoy, _), g in traj.groupby(["convoy", "train"], sort=False):
        label = None
        if convoy not in labelled and len(labelled) < MAX_LEGEND:
            label = convoy
            labelled.add(convoy)
        ax.plot(g["time"] / 60.0, g["position"] / 1000.0, lw=0.7, color=colour[convoy], label=label)
    for st in summary.get("stations", []):
        if st.get("position_m") is not None:
            y = st["position_m"] / 1000.0
            ax.axhline(y, color="0.6", lw=0.5, ls=":")
            ax.text(0, y, st["station"], fontsize=7, va="bottom", color="0.3")
    ax.set(
        xlabel="time [min]",
        ylabel="distance along the route [km]",
        title=f"Train graph {title}".strip(),
    )
    ax.grid(alpha=0.2)
    more = len(convoys) - len(labelled)
    ax.legend(
        title="convoy" + (f" (+{more} more)" if more > 0 else ""),
        fontsize=7,
        ncol=2 if len(labelled) > 12 else 1,
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
    )
    return _save(fig, path or run_dir / "train_graph.png")


def plot_rbd_margin(run_dir: Path, path: Path | None = None) -> Path | None:
    """Every follower's true RBD margin d - d* (4)-(6) over time [m], symmetric-log scale so
    that metres and centimetres both show; below 0 is a violation."""
    traj_file = run_dir / "trajectory.csv"
    if not traj_file.is_file():
        return None
    traj = pd.read_csv(traj_file, usecols=["time", "train", "gap", "safe_gap"])
    traj = traj.dropna(subset=["gap", "safe_gap"])
    if traj.empty:
        return None
    traj["margin"] = traj["gap"] - traj["safe_gap"]
    fig, ax = plt.subplots(figsize=(11, 4.5))
    for _, g in traj.groupby("train", sort=False):
        ax.plot(g["time"] / 60.0, g["margin"], lw=0.5, alpha=0.7)
    worst = float(traj["margin"].min())
    ax.axhline(0.0, color="crimson", lw=1.0, label="RBD (5): margin 0")
    ax.set_yscale("symlog", linthresh=0.1)
    ax.set(
        xlabel="time [min]",
        ylabel="gap - safe gap [m]",
        title=f"Followers' RBD margin (min {worst:.3g} m, {traj['train'].nunique()} followers)",
    )
    ax.grid(alpha=0.2)
    ax.legend(fontsize=8, loc="upper right")
    return _save(fig, path or run_dir / "rbd_margin.png")


def plot_station_throughput(
    run_dir: Path, path: Path | None = None, summary: dict | None = None
) -> Path | None:
    """Trains/h and convoys/h at every station, in line order; a rate from too few passes
    (``reliable`` false) is an empty hatched bar, not a result."""
    summary = summary if summary is not None else _summary(run_dir)
    stations = summary.get("stations", [])
    if not stations:
        return None
    names = [s["station"] for s in stations]
    x = np.arange(len(names))
    fig, ax = plt.subplots(figsize=(max(6.0, 0.6 * len(names) + 2), 4.2))
    for k, (key, label) in enumerate(
        (("trains_per_h", "trains/h"), ("convoys_per_h", "convoys/h"))
    ):
        values = np.array([s.get(key) if s.get(key) is not None else np.nan for s in stations])
        ok = np.array([s.get("reliable", True) for s in stations], dtype=bool)
        xs = x + (k - 0.5) * 0.4
        bars = ax.bar(xs[ok], values[ok], width=0.4, label=label, color=f"C{k}")
        if (~ok).any():
            ax.bar(
                xs[~ok],
                np.nan_to_num(values[~ok]),
                width=0.4,
                fill=False,
                hatch="//",
                edgecolor=bars.patches[0].get_facecolor() if bars.patches else f"C{k}",
                label=f"{label}, too few passes",
            )
    ax.set_xticks(x, names, rotation=45, ha="right", fontsize=8)
    window = (
        f" (whole convoy cycles, warm-up {summary['warmup_s']:.0f} s)"
        if "warmup_s" in summary
        else ""
    )
    ax.set(ylabel="rate [1/h]", title=f"Station throughput{window}")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="lower right", framealpha=0.9)
    return _save(fig, path or run_dir / "throughput.png")


def plot_run(run_dir: str | Path, summary: dict | None = None) -> list[Path]:
    """All figures of a run folder (``summary``: its summary.json, if not written yet);
    returns the paths written."""
    run_dir = Path(run_dir)
    made = [
        plot_train_graph(run_dir, title=f"({run_dir.name})", summary=summary),
        plot_rbd_margin(run_dir),
        plot_station_throughput(run_dir, summary=summary),
    ]
    return [p for p in made if p is not None]
