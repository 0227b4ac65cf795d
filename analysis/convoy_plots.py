"""The paper's Fig. 3 / Fig. 4 panels from a ``trajectory.csv`` of one convoy."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only; no display on servers and CI
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from vc_traci import atomic  # noqa: E402


def _trains(trajectory: pd.DataFrame):
    return [(str(name), group) for name, group in trajectory.groupby("train", sort=True)]


def plot_convoy(trajectory: pd.DataFrame, out_dir: str | Path, title: str = "") -> list[Path]:
    """Write velocity.png, spacing.png and force.png into ``out_dir``; return their paths."""
    out_dir = Path(out_dir)
    trains = _trains(trajectory)
    paths = []

    fig, ax = plt.subplots(figsize=(8, 4))
    for name, g in trains:
        ax.plot(g["time"], g["speed"], label=f"Train {name}")
    ax.set(xlabel="time [s]", ylabel="speed [m/s]", title=f"Train velocity {title}".strip())
    ax.grid(alpha=0.3)
    ax.legend()
    paths.append(_save(fig, out_dir / "velocity.png"))

    fig, ax = plt.subplots(figsize=(8, 4))
    for i, (name, g) in enumerate(trains):
        if g["gap"].isna().all():
            continue
        color = f"C{i}"
        ax.plot(g["time"], g["gap"], color=color, label=f"d_{name} (gap)")
        ax.plot(g["time"], g["safe_gap"], color=color, ls="--", label=f"d*_{name} (safe gap)")
    ax.set(xlabel="time [s]", ylabel="distance [m]", title=f"Inter-train distance {title}".strip())
    ax.grid(alpha=0.3)
    ax.legend()
    paths.append(_save(fig, out_dir / "spacing.png"))

    fig, ax = plt.subplots(figsize=(8, 4))
    for i, (name, g) in enumerate(trains):
        if g["force_ref"].isna().all():
            continue
        color = f"C{i}"
        ax.plot(g["time"], g["force"] / 1e3, color=color, label=f"u_{name}")
        ax.plot(g["time"], g["force_ref"] / 1e3, color=color, ls="--", label=f"u_ref_{name}")
    ax.set(xlabel="time [s]", ylabel="force [kN]", title=f"Control force {title}".strip())
    ax.grid(alpha=0.3)
    ax.legend()
    paths.append(_save(fig, out_dir / "force.png"))
    return paths


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    atomic.save_figure(path, fig)
    plt.close(fig)
    return path
