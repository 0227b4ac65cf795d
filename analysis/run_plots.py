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

from vc_traci import atomic  # noqa: E402
from vc_traci.outputs import find_table, read_table  # noqa: E402

MAX_LEGEND = 12  # convoys named in a legend; more are named on the chart, at their start


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    atomic.save_figure(path, fig)
    plt.close(fig)
    return path


def trajectory_file(run_dir: Path) -> tuple[Path | None, bool]:
    """The run's trajectory and whether it is partial: ``trajectory.parquet`` or
    ``trajectory.csv``, else the ``trajectory.partial/`` or ``trajectory.partial.csv`` of an
    interrupted or killed run (:func:`vc_traci.outputs.find_table`)."""
    found = find_table(run_dir, "trajectory")
    return (None, False) if found is None else (found[0], found[2])


def _read_trajectory(run_dir: Path, columns: list[str]):
    """(frame, " (partial)" or "") of the run's trajectory; (None, "") without one. A partial
    table is read up to its last whole part or line."""
    found = find_table(run_dir, "trajectory")
    if found is None:
        return None, ""
    partial = found[2]
    return read_table(run_dir, "trajectory", columns, partial=partial), (
        " (partial)" if partial else ""
    )


def _summary(run_dir: Path) -> dict:
    f = run_dir / "summary.json"
    return json.loads(f.read_text(encoding="utf-8")) if f.is_file() else {}


def _convoy_of(summary: dict) -> dict[str, str]:
    return {t: name for name, trains in summary.get("convoys", {}).items() for t in trains}


def _group_of(train: str, convoy_of: dict[str, str]) -> str:
    """A train's convoy; without one in summary.json (a partial run, or SUMO's own trains),
    its id before the last "." (``c03.1`` -> ``c03``), as vc_traci names convoys."""
    return convoy_of.get(train) or train.rpartition(".")[0] or train


def _colours(n: int):
    """n distinct colours: tab20's 10 dark shades, its 10 light ones, then tab20b/tab20c (so
    that neighbouring convoys never get two shades of one hue)."""
    tab20 = plt.cm.tab20.colors
    base = [*tab20[0::2], *tab20[1::2], *plt.cm.tab20b.colors, *plt.cm.tab20c.colors]
    return [base[i % len(base)] for i in range(n)]


def plot_train_graph(
    run_dir: Path, path: Path | None = None, title: str = "", summary: dict | None = None
) -> Path | None:
    """Distance along the line [km] against time [min] for every train, coloured by convoy
    (a legend names them), stations as dotted lines. On a line whose trains turn back
    (reversals in the run), the distance is the x coordinate on the network (the chainage of
    a line laid out along x), so that both directions share one chart: a train runs up, turns
    back (a triangle at each reversal) and runs down again, each platform at its own x."""
    summary = summary if summary is not None else _summary(run_dir)
    reverses = bool((summary.get("turnbacks") or {}).get("reversals"))
    columns = ["time", "train", "position"] + (["edge", "lane_pos"] if reverses else [])
    traj, partial = _read_trajectory(run_dir, columns)
    if traj is None:
        return None
    stations = [
        (st["station"], st["position_m"])
        for st in summary.get("stations", [])
        if st.get("position_m") is not None
    ]
    y, ylabel = traj["position"], "distance along the route [km]"
    if reverses:
        on_net = _network_x(traj, summary)
        if on_net is not None:
            traj, places = on_net
            y, ylabel = traj["x"], "x on the network (chainage) [km]"
            stations = [(sid, places[sid]) for sid, _ in stations if sid in places]
    convoy_of = _convoy_of(summary)
    traj["convoy"] = [_group_of(t, convoy_of) for t in traj["train"]]
    convoys = list(dict.fromkeys(traj["convoy"]))
    colour = dict(zip(convoys, _colours(len(convoys)), strict=True))
    fig, ax = plt.subplots(figsize=(11, 6.5))
    # Few convoys: a legend; many: each named on the chart where its first train starts.
    in_legend = len(convoys) <= MAX_LEGEND
    labelled = set()
    for (convoy, _), g in traj.groupby(["convoy", "train"], sort=False):
        label = None
        if convoy not in labelled:
            labelled.add(convoy)
            if in_legend:
                label = convoy
            else:
                ax.annotate(
                    convoy,
                    (g["time"].iloc[0] / 60.0, y[g.index[0]] / 1000.0),
                    fontsize=6,
                    color=colour[convoy],
                    rotation=90,
                    va="top",
                    ha="center",
                    xytext=(0, -3),
                    textcoords="offset points",
                )
        ax.plot(g["time"] / 60.0, y[g.index] / 1000.0, lw=0.7, color=colour[convoy], label=label)
    if reverses and "x" in traj:
        turns = find_table(run_dir, "turnbacks", partial=False)
        events = read_table(run_dir, "turnbacks", partial=False) if turns else None
        by_train = {t: g for t, g in traj.groupby("train")}
        ts, xs = [], []
        for r in [] if events is None else events.itertuples():
            g = by_train.get(r.train)
            if g is not None and not g.empty:
                k = int(np.argmin(np.abs(g["time"].to_numpy() - r.time)))
                ts.append(r.time / 60.0)
                xs.append(g["x"].iloc[k] / 1000.0)
        ax.scatter(ts, xs, marker="<", s=14, color="0.25", zorder=3, label=f"reversal ({len(ts)})")
    labels: dict[tuple[bool, float], list[str]] = {}
    for k, (sid, at_m) in enumerate(stations):
        ax.axhline(at_m / 1000.0, color="0.6", lw=0.5, ls=":")
        # Two directions: the platforms of the way back (the second half of them in route
        # order) labelled at the right, the others at the left; platforms side by side (a
        # terminal's two tracks) in one label.
        right = reverses and k >= len(stations) / 2
        labels.setdefault((bool(right), round(float(at_m))), []).append(sid)
    for (right, at_m), ids in labels.items():
        ax.text(
            1.0 if right else 0.0,
            at_m / 1000.0,
            "/".join(dict.fromkeys(ids)),
            fontsize=7,
            va="bottom",
            ha="right" if right else "left",
            color="0.3",
            transform=ax.get_yaxis_transform(),
        )
    ax.set(xlabel="time [min]", ylabel=ylabel, title=f"Train graph {title}{partial}".strip())
    ax.grid(alpha=0.2)
    # A group of SUMO's own trains (--no-vc, compare's block modes) is a timetable group.
    what = "convoy" if summary.get("mode", "virtual_coupling") == "virtual_coupling" else "group"
    title_text = (
        what if in_legend else f"{len(convoys)} {what}s, one colour each\n(named at their start)"
    )
    if in_legend or reverses:
        ax.legend(title=title_text, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    else:
        ax.text(1.01, 1.0, title_text, transform=ax.transAxes, fontsize=8, va="top")
    return _save(fig, path or run_dir / "train_graph.png")


def plot_rbd_margin(run_dir: Path, path: Path | None = None) -> Path | None:
    """Every follower's true RBD margin d - d* (4)-(6) over time [m], symmetric-log scale so
    that metres and centimetres both show; below 0 is a violation."""
    traj, partial = _read_trajectory(run_dir, ["time", "train", "gap", "safe_gap", "delayed"])
    if traj is None:
        return None
    traj = traj.dropna(subset=["gap", "safe_gap"])
    if traj.empty:
        return None
    traj["margin"] = traj["gap"] - traj["safe_gap"]
    fig, ax = plt.subplots(figsize=(11, 4.5))
    # A train is a follower for stretches (released, coupled again, turned back as a convoy
    # in reversed order): no line across the time it was none.
    steps = np.diff(np.unique(traj["time"].to_numpy()))
    sample_s = float(steps.min()) if len(steps) else 1.0
    for _, g in traj.groupby("train", sort=False):
        t, m = g["time"].to_numpy() / 60.0, g["margin"].to_numpy()
        cut = np.flatnonzero(np.diff(t) * 60.0 > 1.5 * sample_s) + 1
        ax.plot(np.insert(t, cut, np.nan), np.insert(m, cut, np.nan), lw=0.5, alpha=0.7)
    # Delay episodes: the samples at which some follower's T2T data was late (9), shaded.
    late = np.unique(traj.loc[traj["delayed"].astype(bool), "time"].to_numpy()) / 60.0
    if len(late):
        cut = np.flatnonzero(np.diff(late) * 60.0 > 1.5 * sample_s) + 1
        for k, span in enumerate(np.split(late, cut)):
            ax.axvspan(
                span[0] - sample_s / 120.0,
                span[-1] + sample_s / 120.0,
                color="orange",
                alpha=0.25,
                lw=0,
                label="T2T data late (a delay episode)" if k == 0 else None,
            )
    worst = float(traj["margin"].min())
    ax.axhline(0.0, color="crimson", lw=1.0, label="RBD (5): margin 0")
    ax.set_yscale("symlog", linthresh=0.1)
    top = float(traj["margin"].max())
    ax.set_ylim(top=max(1.0, top) * 2.0)  # the largest margin shows, not clipped
    ax.set(
        xlabel="time [min]",
        ylabel="gap - safe gap [m]",
        title=f"Followers' RBD margin (min {worst:.3g} m, {traj['train'].nunique()} followers)"
        + partial,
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
    planned = summary.get("planned_trains_per_h")
    if planned:
        ax.axhline(planned, color="k", linestyle="--", linewidth=1)
        ax.plot([], [], "k--", linewidth=1, label=f"timetable {planned:.1f} trains/h")
    ax.set_xticks(x, names, rotation=45, ha="right", fontsize=8)
    window = (
        f" (whole convoy cycles, warm-up {summary['warmup_s']:.0f} s)"
        if "warmup_s" in summary
        else ""
    )
    ax.set(ylabel="rate [1/h]", title=f"Station throughput{window}")
    ax.grid(axis="y", alpha=0.3)
    # Beside the axes: inside, the legend covered a bar.
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), framealpha=0.9)
    return _save(fig, path or run_dir / "throughput.png")


def _lane_shapes(net_file: Path) -> dict[str, tuple[np.ndarray, float]]:
    """Lane 0 of every edge (and internal edge): its shape [m] and SUMO length [m]."""
    import xml.etree.ElementTree as ET

    out = {}
    for edge in ET.parse(net_file).getroot().iter("edge"):
        lane = edge.find("lane")
        if lane is None or not lane.get("shape"):
            continue
        pts = np.array([[float(v) for v in p.split(",")[:2]] for p in lane.get("shape").split()])
        out[edge.get("id")] = (pts, float(lane.get("length", "0")))
    return out


def _x_on_lane(shape: np.ndarray, length: float, pos: float) -> float:
    """The x coordinate [m] at lane position ``pos`` (SUMO scales a lane's position to its
    shape when the lane's length differs from the shape's)."""
    seg = np.hypot(*np.diff(shape, axis=0).T)
    total = seg.sum()
    s = pos * (total / length) if length > 0 else pos
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    return float(np.interp(min(max(s, 0.0), total), cum, shape[:, 0]))


def _network_x(traj, summary: dict):
    """(the trajectory samples on a known lane with their x coordinate [m] in column ``x``,
    {stopping place id: x of its far end [m]}) from the scenario's net and additional files;
    None where the scenario cannot be read (a run folder moved away from it)."""
    import xml.etree.ElementTree as ET

    from vc_traci.config import find_scenario, read_sumocfg
    from vc_traci.errors import ConfigError

    try:
        folder = find_scenario(summary["scenario"])
        cfg = next(Path(folder).glob("*.sumocfg"))
        files = read_sumocfg(cfg, str(cfg))
        shapes = _lane_shapes(files["net-file"][0])
        places = {}
        for add in files.get("additional-files", []):
            for el in ET.parse(add).getroot():
                edge = (el.get("lane") or "").rpartition("_")[0]
                if el.tag in ("trainStop", "busStop") and edge in shapes:
                    places[el.get("id")] = _x_on_lane(
                        *shapes[edge], float(el.get("endPos", shapes[edge][1]))
                    )
    except (KeyError, StopIteration, OSError, ValueError, ET.ParseError, ConfigError):
        return None
    traj = traj[traj["edge"].isin(shapes.keys())].copy()
    traj["x"] = [
        _x_on_lane(*shapes[e], p) for e, p in zip(traj["edge"], traj["lane_pos"], strict=True)
    ]
    return traj, places


def plot_coupling_graph(
    run_dir: Path, path: Path | None = None, summary: dict | None = None
) -> Path | None:
    """For runs with couplings (the couplings table): every train's x coordinate on the network
    [km] against time [min], coloured by the edge it started on (its branch), couplings as
    green and decouplings as red triangles: convoys forming where branches merge and splitting
    before they part. On a line laid out along x (metro_line_one_way, y_line) x is the chainage."""
    if find_table(run_dir, "couplings", partial=False) is None:
        return None
    events = read_table(run_dir, "couplings", partial=False)
    if events.empty:
        return None
    traj, partial = _read_trajectory(run_dir, ["time", "train", "edge", "lane_pos"])
    # ``run`` draws before it writes summary.json: it passes the summary.
    summary = summary if summary is not None else _summary(run_dir)
    on_net = _network_x(traj, summary)
    if on_net is None:
        return None
    traj = on_net[0]
    first_edge = traj.groupby("train", sort=False)["edge"].first()
    branches = list(dict.fromkeys(first_edge))
    hues = plt.cm.tab10.colors
    colour = {b: hues[(2 * k) % len(hues)] for k, b in enumerate(branches)}  # far apart
    fig, ax = plt.subplots(figsize=(11, 6.5))
    labelled = set()
    for train, g in traj.groupby("train", sort=False):
        b = first_edge[train]
        label = None if b in labelled else f"from {b}"
        labelled.add(b)
        ax.plot(g["time"] / 60.0, g["x"] / 1000.0, lw=0.7, color=colour[b], label=label)
    by_train = {t: g for t, g in traj.groupby("train")}
    for kind, marker, c in (("coupling", "^", "tab:green"), ("decoupling", "v", "tab:red")):
        e = events[events["event"] == kind]
        xs, ts = [], []
        for r in e.itertuples():
            g = by_train.get(r.follower)
            if g is None or g.empty:
                continue
            k = int(np.argmin(np.abs(g["time"].to_numpy() - r.time)))
            ts.append(r.time / 60.0)
            xs.append(g["x"].iloc[k] / 1000.0)
        ax.scatter(ts, xs, marker=marker, s=36, color=c, zorder=3, label=f"{kind} ({len(ts)})")
    ax.set(
        xlabel="time [min]",
        ylabel="x on the network [km]",
        title=f"Convoys forming and splitting ({run_dir.name}){partial}",
    )
    ax.grid(alpha=0.2)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return _save(fig, path or run_dir / "coupling_graph.png")


def plot_headways(run_dir: Path, path: Path | None = None, summary: dict | None = None):
    """Every headway at every station [s] (the headways table): within a convoy (front to
    front of a follower behind its predecessor) and between convoys, in line order, the
    median of each a bar across its station."""
    if not find_table(run_dir, "headways", partial=False):
        return None
    hw = read_table(run_dir, "headways", partial=False)
    if hw.empty:
        return None
    summary = summary if summary is not None else _summary(run_dir)
    order = [st["station"] for st in summary.get("stations", [])]
    order += [sid for sid in dict.fromkeys(hw["station"]) if sid not in order]
    at = {sid: k for k, sid in enumerate(order)}
    fig, ax = plt.subplots(figsize=(max(6.0, 0.45 * len(order) + 2.5), 4.5))
    for k, (kind, colour) in enumerate((("within", "tab:red"), ("between", "tab:blue"))):
        g = hw[hw["kind"] == kind]
        if g.empty:
            continue
        x = g["station"].map(at).to_numpy(float) + (k - 0.5) * 0.3
        ax.scatter(x, g["headway_s"], s=6, alpha=0.35, color=colour, label=f"{kind} convoys")
        med = g.groupby("station")["headway_s"].median()
        xm = med.index.map(at).to_numpy(float) + (k - 0.5) * 0.3
        ax.hlines(med.to_numpy(), xm - 0.14, xm + 0.14, color=colour, lw=2)
    ax.plot([], [], color="k", lw=2, label="median")
    ax.set_xticks(range(len(order)), order, rotation=45 if len(order) > 8 else 0, fontsize=8)
    ax.set_yscale("log")
    ax.set(ylabel="headway [s] (front to front, 1 m past the platform)", title="Headways")
    ax.grid(axis="y", alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return _save(fig, path or run_dir / "headways.png")


def plot_run(run_dir: str | Path, summary: dict | None = None) -> list[Path]:
    """All figures of a run folder (``summary``: its summary.json, if not written yet);
    returns the paths written. A folder of an interrupted or killed run (its
    partial tables) gets the train graph and the RBD margin, titled "(partial)"; the
    station throughput needs summary.json."""
    run_dir = Path(run_dir)
    made = [
        plot_train_graph(run_dir, title=f"({run_dir.name})", summary=summary),
        plot_rbd_margin(run_dir),
        plot_station_throughput(run_dir, summary=summary),
        plot_headways(run_dir, summary=summary),
        plot_coupling_graph(run_dir, summary=summary),
    ]
    return [p for p in made if p is not None]
