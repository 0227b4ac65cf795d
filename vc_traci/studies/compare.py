"""Capacity of a line in each operating mode, like for like, beside the theory.

For each platform rule (``train``: every platform one train long, ``convoy``: one convoy long;
:func:`vc_traci.studies.capacity.platform_length_m`) the same infrastructure is generated for
all three modes, and each mode runs a saturated demand:

- ``fixed_block`` / ``moving_block``: independent trains under SUMO's Rail model and signals.
  With convoy-long platforms, moving block queues several trains into one platform.
- ``virtual_coupling``: convoys under the HOCBF controller, separated by the line's signalling.
  The station policy follows the platform rule: ``sequential`` (train by train) on train-long
  platforms, ``convoy`` (the whole convoy dwells at once) on convoy-long ones.

Each run is measured in steady state (:func:`measure`): after a warm-up (the first pass at the
last station: the line is occupied end to end), in whole convoy cycles, and long enough that
every station has at least ``min_passes`` passes (the demand grows and the run is repeated
until it has). The line capacity is the bottleneck station's rate; the theoretical minimum
headway at the bottleneck (:mod:`vc_traci.studies.theory`) is printed beside it.
"""

from __future__ import annotations

import json
import math
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path

from .. import atomic
from ..config import load_scenario
from ..errors import ConfigError
from . import theory
from .capacity import (
    MODES,
    SIGNALLING,
    common_stations,
    run_in_child,
    station_policy_for,
    write_saturated_scenario,
)
from .isolation import run_json_child

MIN_PASSES = 30
MAX_ATTEMPTS = 4
HORIZON_S = 6 * 3600.0  # cap of a saturated run; it ends when the last train has left
COMPARISON_COLUMNS = [
    "platforms",
    "mode",
    "signalling",
    "bottleneck",
    "bottleneck_kind",
    "tied",
    "trains_per_h",
    "convoys_per_h",
    "over_block_system",
    "theory_trains_per_h",
    "sim_over_theory",
    "passes",
    "warmup_s",
    "window_s",
    "convoy_size",
    "theory_bottleneck",
    "theory_bottleneck_kind",
    "theory_binding",
    "n_convoys",
    "attempts",
    "reliable",
    "collisions",
    "min_rbd_margin_m",
    "energy_kwh_per_train_km",
    "note",
]


@dataclass(frozen=True)
class Job:
    """One saturated run: a platform rule, a mode, a convoy size and the block system between
    trains (the mode itself for fixed and moving block; between convoys for VC)."""

    platforms: str
    mode: str
    convoy_size: int
    signalling: str = "fixed_block"

    @property
    def series(self) -> str:
        """The run's name in tables and figures: the mode, or VC over its block system."""
        from analysis.metrics import series_name

        return series_name(self.mode, self.signalling)

    @property
    def folder(self) -> str:
        return f"{self.platforms}/{self.series}/size{self.convoy_size}"

    @property
    def policy(self) -> str:
        return station_policy_for(self.platforms, self.convoy_size)


def jobs_for(platforms, sizes, modes=MODES, vc_signalling=SIGNALLING) -> list[Job]:
    """Runs of a comparison: every mode for every size and platform rule, VC over each block
    system of ``vc_signalling``, except that on train-long platforms the independent-train
    modes do not depend on the convoy size."""
    out = []
    for rule in platforms:
        for mode in modes:
            for signalling in vc_signalling if mode == "virtual_coupling" else (mode,):
                for size in sizes:
                    if mode != "virtual_coupling" and rule == "train" and size != sizes[0]:
                        continue
                    out.append(Job(rule, mode, size, signalling))
    return out


def measure(run_dir: Path, mode: str, min_passes: int, warmup_s: float | None = None):
    """Steady-state station metrics of a finished run folder (from its passes table).

    Independent trains (fixed and moving block) count each train as its own convoy. Returns
    ``(stations, capacity, warmup_s, summary)`` (:func:`analysis.metrics.station_summary`,
    :func:`analysis.metrics.line_capacity`, the warm-up used [s], the run's summary.json).
    """

    from analysis import metrics

    from ..outputs import read_table

    summary = json.loads((run_dir / "summary.json").read_text())
    passes = read_passes(run_dir)
    convoy_of = (
        {t: name for name, c in summary["convoys"].items() for t in c}
        if mode == "virtual_coupling"
        else {}
    )
    order = [st["station"] for st in summary["stations"]]
    positions = {st["station"]: st.get("position_m") for st in summary["stations"]}
    if warmup_s is None:
        # Batches of whole convoys (and of 6 independent trains: platforms shared by 2 or 3).
        sizes = [len(c) for c in summary["convoys"].values()]
        batch = max(sizes) if convoy_of and sizes and max(sizes) > 1 else 6
        warm = metrics.warmup_from_passes(passes, order, batch)
    else:
        warm = warmup_s
    stations = metrics.station_summary(
        passes, convoy_of, order, warmup_s=warm, min_passes=min_passes
    )
    for st in stations:
        st["position_m"] = positions.get(st["station"])
    turnbacks = []
    if (summary.get("turnbacks") or {}).get("reversals"):
        # Each reversal a pass of its pocket, in the same window as the stations.
        reversals = read_table(run_dir, "turnbacks", partial=False)
        turnbacks = metrics.turnback_summary(reversals, convoy_of, warm, min_passes)
    cap = metrics.line_capacity(stations, turnbacks, saturated=True)
    places = [dict(st, kind="station") for st in stations]
    if turnbacks:
        # Route order: a turnback before the first station whose first pass comes after its
        # first reversal (a saturated copy turns back once).
        first = passes.groupby("station")["time"].min().to_dict()
        for tb in turnbacks:
            at = float(reversals.loc[reversals["turnback"] == tb["turnback"], "time"].min())
            k = next(
                (i for i, p in enumerate(places) if first.get(p["station"], -1.0) > at),
                len(places),
            )
            places.insert(k, dict(tb, station=tb["turnback"], kind="turnback"))
    return places, cap, warm, summary


def name_tied_bottleneck(cap: dict, places: list[dict], theory_bottleneck: dict | None) -> dict:
    """The line capacity with its bottleneck named by the theory where the simulated rates
    tie: in saturation every place after the bottleneck runs at its rate, and every place
    before it once the queue has reached it, so the rates alone cannot tell which of the
    tied places binds. Among them, the one the theory names (when it is one of them)."""
    if not theory_bottleneck or theory_bottleneck.get("station") not in (cap.get("tied") or []):
        return cap
    place = next(p for p in places if p["station"] == theory_bottleneck["station"])
    return {
        **cap,
        "bottleneck": place["station"],
        "bottleneck_kind": place["kind"],
        "trains_per_h": place["trains_per_h"],
        "convoys_per_h": place["convoys_per_h"],
        "passes": place["passes"],
        "window_s": place["window_s"],
        "reliable": bool(place.get("reliable")),
    }


def read_passes(run_dir: Path):
    """A finished run's passes (``passes.parquet`` or ``passes.csv``); station and train ids
    stay strings (ids such as ``1`` or ``01`` would otherwise be read as numbers and match no
    station or convoy). Pass times are taken at their physical precision (1 ms,
    :data:`vc_traci.outputs.DECIMALS`), as passes.csv has them: the rates of a study do not
    depend on the format its runs wrote."""
    from ..outputs import read_table, rounded

    return rounded(read_table(run_dir, "passes", partial=False))


def _initial_convoys(size: int, min_passes: int) -> int:
    # The first station sees the trains released during the warm-up (about one line run,
    # ~20 min) before its window opens: start with that many more and grow if short.
    return max(3, math.ceil((min_passes + 40) / size) + 1)


def theory_in_child(folder, mode: str, signalling: str):
    """:func:`theory.station_headways` in a child interpreter, so that the theory of several
    jobs runs in parallel like their simulations."""
    import pandas as pd

    records = run_json_child(
        "vc_traci.studies.theory", [str(folder), mode, signalling], f"theory of {mode}"
    )
    return pd.DataFrame(records)


def demand_for(run_dir: Path, warmup_s: float, min_passes: int, size: int) -> int:
    """Convoys a saturated run needs so that every station has ``min_passes`` passes after
    the warm-up, from a run that had too few: the trains that pass a station before the
    warm-up do so whatever follows them (extrapolated at the station's rate where the run
    ran out of trains before the warm-up), and two more convoys cover the cut to whole
    cycles."""

    from analysis import metrics

    passes = read_passes(run_dir)
    need = 0.0
    for _, g in passes.groupby("station"):
        t = g["time"].to_numpy()
        before = float((t < warmup_s).sum())
        if before == len(t):  # exhausted before the warm-up: extrapolate
            rate = metrics.rate_per_h(t)
            before = rate * (warmup_s - t.min()) / 3600.0 if rate == rate else before
        need = max(need, before + min_passes)
    return math.ceil(1.05 * need / size) + 2


def write_job_scenario(job: Job, scenario, out_dir: Path, n_convoys: int) -> Path:
    """The saturated scenario of a job in ``out_dir/<job folder>/scenario`` (its station
    policy, size and platform rule, ``n_convoys`` convoys, the runs' horizon)."""
    return write_saturated_scenario(
        replace(scenario, station_policy=job.policy),
        out_dir / job.folder / "scenario",
        job.mode,
        n_convoys,
        convoy_size=job.convoy_size,
        duration_s=HORIZON_S,
        platforms=job.platforms,
    )


def run_job(
    job: Job,
    scenario,
    out_dir: Path,
    min_passes: int,
    warmup_s: float | None,
    n_convoys: int | None = None,
    trunk: list[str] | None = None,
) -> dict:
    """Run one job, growing the demand until every station has ``min_passes`` passes.
    ``trunk`` (:func:`~vc_traci.studies.capacity.common_stations`): the stations the line's
    capacity is measured at when branches merge (None: all)."""
    n = n_convoys or _initial_convoys(job.convoy_size, min_passes)
    run_dir = out_dir / job.folder
    # The block system between VC convoys (fixed and moving block: their own).
    vc_signalling = job.signalling if job.mode == "virtual_coupling" else "fixed_block"
    for attempt in range(1, MAX_ATTEMPTS + 1):
        folder = write_job_scenario(job, scenario, out_dir, n)
        run_in_child(str(folder), str(run_dir), job.mode, vc_signalling)
        stations, cap, warm, summary = measure(run_dir, job.mode, min_passes, warmup_s)
        fewest = min((st["passes"] for st in stations), default=0)
        if fewest >= min_passes or attempt == MAX_ATTEMPTS:
            break
        n = max(n + 1, demand_for(run_dir, warm, min_passes, job.convoy_size))
    table = theory_in_child(folder, job.mode, vc_signalling)
    theory_of = dict(zip(table["station"], table["trains_per_h"], strict=True))
    for st in stations:
        st["theory_trains_per_h"] = theory_of.get(st["station"])
    note = ""
    if trunk:
        # Branches that merge: the capacity is the trunk's (branch stations see only their
        # share of the trains). The theory is the first origin's route alone: a bound that
        # leaves out the merge's conflicts.
        from analysis import metrics

        cap = metrics.line_capacity(
            [st for st in stations if st["station"] in trunk], saturated=True
        )
        table = table[table["station"].isin(trunk)]
        note = f"trunk {'/'.join(trunk)}; theory of one route (merge conflicts not modelled)"
    if summary.get("ended") == "deadlock":
        # The rate is measured, but a run that locks up is a result to see, not to hide.
        at = (summary.get("deadlock") or {}).get("at_s")
        what = "the run ended in a deadlock" + (f" at {at:.0f} s" if at is not None else "")
        note = "; ".join(x for x in (note, what) if x)
    th = theory.bottleneck(table)
    cap = name_tied_bottleneck(cap, stations, th)
    sim = cap["trains_per_h"]
    row = {
        "platforms": job.platforms,
        "mode": job.mode,
        "signalling": job.signalling,
        "bottleneck": cap["bottleneck"],
        "bottleneck_kind": cap["bottleneck_kind"],
        "tied": " ".join(cap.get("tied") or []),
        "trains_per_h": sim,
        "convoys_per_h": cap["convoys_per_h"],
        "theory_trains_per_h": th["trains_per_h"],
        "sim_over_theory": sim / th["trains_per_h"] if sim and th["trains_per_h"] else None,
        "passes": cap["passes"],
        "warmup_s": warm,
        "window_s": cap["window_s"],
        "convoy_size": job.convoy_size,
        "theory_bottleneck": th["station"],
        "theory_bottleneck_kind": th["kind"],
        "theory_binding": th["binding"],
        "n_convoys": n,
        "attempts": attempt,
        "reliable": cap["reliable"],
        "collisions": summary["collisions"],
        "min_rbd_margin_m": summary["min_rbd_margin_m"],
        # The whole run's (warm-up included): every train's traction work less the share of
        # braking recovered, per train-km.
        "energy_kwh_per_train_km": (summary.get("energy") or {}).get("net_kwh_per_train_km"),
        "note": note,
    }
    return {"row": row, "stations": stations}


def compare(
    scenario_path: str | Path,
    out_dir: str | Path,
    platforms=("train", "convoy"),
    sizes=None,
    modes=MODES,
    min_passes: int = MIN_PASSES,
    warmup_s: float | None = None,
    vc_signalling=SIGNALLING,
    workers: int = 2,
    progress: bool = True,
    n_convoys: int | None = None,
):
    """Every mode on every platform rule (and convoy size); writes ``comparison.csv``,
    ``stations_by_mode.csv``, ``throughput_<platforms>.png``, the train graphs and, for more
    than one size, ``capacity_curve.csv`` / ``capacity_curve.png``. Returns the comparison
    table (pandas). ``n_convoys`` is the first demand tried (default: from ``min_passes``)."""
    import pandas as pd

    from analysis import capacity_plots

    scenario = load_scenario(scenario_path)
    if not scenario.convoys:
        raise ConfigError(
            "convoys",
            "compare copies the scenario's first convoy into a saturated demand: give at "
            "least one in [convoys] (dynamic coupling alone names none)",
            str(scenario.config_file),
        )
    own = len(scenario.convoys[0])
    sizes = list(dict.fromkeys(sizes or [own]))
    if any(s < 1 for s in sizes):
        raise ConfigError("--sizes", f"convoy sizes must be >= 1, got {sizes}")
    if warmup_s is not None and warmup_s >= HORIZON_S:
        # No pass could ever be counted: every run would be repeated with more trains in vain.
        raise ConfigError(
            "--warmup", f"must be below the runs' horizon of {HORIZON_S:g} s, got {warmup_s:g}"
        )
    # The tables are for the scenario's own convoy size when it is swept, else the first.
    table_size = own if own in sizes else sizes[0]
    sizes = [table_size] + sorted(s for s in sizes if s != table_size)
    out_dir = Path(out_dir)
    if isinstance(vc_signalling, str):
        vc_signalling = (vc_signalling,)
    for name in vc_signalling:
        if name not in SIGNALLING:
            raise ConfigError("vc_signalling", f"must be among {SIGNALLING}, got {name!r}")
    jobs = jobs_for(platforms, sizes, modes, vc_signalling)
    # Every scenario is generated (and so validated) before the first run starts. A convoy
    # size the line cannot take under a platform rule (no room for its platforms) is
    # reported, not run; any other problem is the user's to fix.
    infeasible: dict[Job, str] = {}
    for job in jobs:
        try:
            load_scenario(write_job_scenario(job, scenario, out_dir, 2))
        except ConfigError as err:
            if "more track upstream" not in str(err):
                raise
            if job.convoy_size == sizes[0]:
                raise ConfigError(
                    "--sizes",
                    f"convoys of {job.convoy_size} on {job.platforms}-long platforms do not fit "
                    f"this line: {err.field}: {err.problem}",
                    str(scenario.config_file),
                ) from None
            infeasible[job] = str(err)
    jobs = [j for j in jobs if j not in infeasible]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(jobs), desc="capacity runs", unit="run")
    results: dict[Job, dict] = {}
    trunk = common_stations(scenario)

    def one(job):
        res = run_job(job, scenario, out_dir, min_passes, warmup_s, n_convoys, trunk)
        if bar is not None:
            bar.update(1)
        return job, res

    with ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        for job, res in pool.map(one, jobs):
            results[job] = res
    if bar is not None:
        bar.close()
    rows = [results[j]["row"] for j in jobs] + [
        {
            "platforms": j.platforms,
            "mode": j.mode,
            "signalling": j.signalling,
            "convoy_size": j.convoy_size,
            "passes": 0,
            "reliable": False,
            "note": f"does not fit: {why.split(': ', 1)[-1]}",
        }
        for j, why in infeasible.items()
    ]
    over_block_system(rows)
    stations = [
        {
            "platforms": j.platforms,
            "mode": j.mode,
            "signalling": j.signalling,
            "convoy_size": j.convoy_size,
            **st,
        }
        for j in jobs
        for st in results[j]["stations"]
    ]
    table = pd.DataFrame(rows, columns=COMPARISON_COLUMNS)
    atomic.write_csv(out_dir / "comparison.csv", table)
    atomic.write_csv(out_dir / "stations_by_mode.csv", pd.DataFrame(stations))
    capacity_plots.plot_comparison(out_dir)
    return table


def over_block_system(rows: list[dict]) -> None:
    """Each row's rate over that of the block system it runs on, same platform rule (VC over
    fixed block against fixed block, ...; a block system against itself: 1)."""
    block = {
        (r["platforms"], r["mode"]): r.get("trains_per_h")
        for r in rows
        if r["mode"] != "virtual_coupling"
    }
    for r in rows:
        base, rate = block.get((r["platforms"], r.get("signalling"))), r.get("trains_per_h")
        r["over_block_system"] = rate / base if base and rate else None


def table_rows(table, size: int | None = None):
    """The rows of one convoy size (the first one by default), per platform rule."""
    size = int(table["convoy_size"].iloc[0]) if size is None else size
    for rule, g in table.groupby("platforms", sort=False):
        # Independent-train rows of train-long platforms exist for the first size only.
        rows = g[
            (g["convoy_size"] == size) | ((g["mode"] != "virtual_coupling") & (rule == "train"))
        ]
        yield rule, rows.drop_duplicates(["mode", "signalling"])


def ratio_table(table, size: int | None = None) -> str:
    """One table per platform rule: bottleneck rate per mode (VC over each block system), the
    theory, the ratio, the passes and the window, the ratio to the block system the row runs
    on, and the ratios to fixed and moving block."""
    from analysis import metrics

    out = []
    for rule, rows in table_rows(table, size):
        records = rows.to_dict("records")
        by_mode = {metrics.series_name(r["mode"], r["signalling"]): r for r in records}
        fb = by_mode.get("fixed_block", {}).get("trains_per_h")
        mb = by_mode.get("moving_block", {}).get("trains_per_h")
        out.append(f"platforms = {rule} (convoy size {int(rows['convoy_size'].max())})")
        out.append(
            f"{'mode':24} {'signalling':>13} {'bottleneck':>10} {'trains/h':>9} "
            f"{'convoys/h':>10} {'theory':>8} {'sim/th':>7} {'passes':>7} {'window s':>9} "
            f"{'/block':>7} {'/fixed':>7} {'/moving':>8}"
        )
        for r in records:

            def f(x, w, p=1):
                ok = x is not None and not (isinstance(x, float) and math.isnan(x))
                return f"{x:{w}.{p}f}" if ok else f"{'-':>{w}}"

            def ratio(base, value=r["trains_per_h"]):
                return f(value / base if base and value else None, 7, 2)

            flag = "" if r["reliable"] else "  (few passes)"
            out.append(
                f"{r['mode']:24} {r['signalling']:>13} {str(r['bottleneck']):>10} "
                f"{f(r['trains_per_h'], 9)} {f(r['convoys_per_h'], 10)} "
                f"{f(r['theory_trains_per_h'], 8)} {f(r['sim_over_theory'], 7, 3)} "
                f"{int(r['passes']):7d} {f(r['window_s'], 9, 0)} "
                f"{f(r.get('over_block_system'), 7, 2)} {ratio(fb)} {ratio(mb):>8}{flag}"
            )
        out.append("")
    out.append(
        "trains/h at the bottleneck in steady state: passes after the warm-up, in whole convoy "
        "cycles; signalling: the block system between trains (VC: between convoys); /block: "
        "over that block system; theory: minimum headway from the model's rules "
        "(docs/capacity.md)"
    )
    return "\n".join(out)
