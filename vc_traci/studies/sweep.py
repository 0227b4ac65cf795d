"""Capacity studies over a parameter grid, each run in its own process, resumable.

Spec (TOML)::

    scenario = "sumo_scenarios/metro_line_one_way"   # relative to the spec file
    duration_s = 1800.0
    mode = "virtual_coupling"                 # default of runs whose grid has no mode
    n_convoys = 30                            # saturation: convoys queued at the origin
    # n_trains = 90                           # or: this many trains, in convoys of the size
    min_passes = 10                           # fewer at the bottleneck: flagged unreliable
    warmup_s = 1200.0                         # optional; default: detected (first pass at the
                                              # last station)
    theory = true                             # theoretical bottleneck rate beside each run
    [grid]                                    # every combination is one run
    mode = ["fixed_block", "moving_block", "virtual_coupling"]
    convoy_size = [1, 2, 3, 4]                # 1: independent trains
    tau_s = [0.0, 0.4]
    d0_m = [10.0]
    eps_c_s = [5.0]
    headway_s = [0.0]                         # 0: saturated; > 0: one convoy every headway_s
    station_policy = ["convoy", "sequential"]
    signalling = ["fixed_block"]             # between VC convoys; or "moving_block"
    platforms = ["train", "convoy", "as_is"]  # VC station policy follows it unless given

Metrics of a run: the steady-state rate at the bottleneck station after the detected warm-up, in
whole convoy cycles (:func:`vc_traci.studies.compare.measure`), with its passes and window, and
the theoretical bottleneck rate (:mod:`vc_traci.studies.theory`).

Before the first run, every grid point's scenario is generated in a temporary folder and loaded
(no SUMO), so a bad point fails the sweep with one line and nothing is run. Parameters that do
not apply to a point's mode (``station_policy``, ``signalling``, ``tau_s`` without VC) are not
errors: they just make no difference.

Each finished run appends one row (its parameters, then its metrics) to ``DIR/results.csv`` at
once, so a killed sweep loses only the runs in flight; the same command skips every run already
in the file.
"""

from __future__ import annotations

import csv
import hashlib
import itertools
import json
import os
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

from .. import checks
from ..config import STATION_POLICIES, _read_toml
from ..errors import ConfigError, VcTraciError
from .capacity import MODES, SIGNALLING
from .isolation import exit_with_parent, run_json_child

PLATFORMS = ("train", "convoy", "as_is")
GRID_KEYS = {
    "mode": str,
    "convoy_size": int,
    "tau_s": float,
    "d0_m": float,
    "eps_c_s": float,
    "headway_s": float,
    "station_policy": str,
    "class_k": str,
    "n_convoys": int,
    "signalling": str,
    "platforms": str,
}
# Each grid value: (low, low excluded, high) for numbers, the choices for strings.
GRID_RANGES = {
    "mode": MODES,
    "convoy_size": (1, False, 100),
    "tau_s": (0.0, False, checks.MAX_TIME_S),
    "d0_m": (0.0, True, 1e4),
    "eps_c_s": (0.0, True, 1e4),
    "headway_s": (0.0, False, 1e6),
    "n_convoys": (1, False, 10_000),
    "station_policy": STATION_POLICIES,
    "class_k": ("square", "signed_square", "linear"),
    "signalling": SIGNALLING,
    "platforms": PLATFORMS,
}
METRICS = [
    "bottleneck",
    "bottleneck_kind",
    "trains_per_h",
    "convoys_per_h",
    "passes",
    "reliable",
    "warmup_s",
    "window_s",
    "theory_trains_per_h",
    "sim_over_theory",
    "mean_within_convoy_headway_s",
    "mean_between_convoy_headway_s",
    "min_rbd_margin_m",
    "collisions",
    "infeasible_steps",
    "energy_kwh_per_train_km",
    "wall_s",
    "sim_s",
]
MAX_RESUBMITS = 3  # a run lost with its Dask worker is submitted again at most this often
PARAMS = [
    "run_id",
    "mode",
    "duration_s",
    "n_convoys",
    "n_trains",
]  # then the other grid keys, sorted
SPEC_KEYS = {
    "scenario",
    "duration_s",
    "mode",
    "n_convoys",
    "n_trains",
    "min_passes",
    "warmup_s",
    "theory",
    "grid",
}


def load_spec(path: str | Path) -> dict:
    """Load and validate a sweep spec; every problem names the spec file and the field."""
    path = Path(path)
    src = str(path)
    data = _read_toml(path)
    checks.check_keys(data, SPEC_KEYS, "", src)
    if "scenario" not in data:
        raise ConfigError("scenario", "missing: the scenario folder to study", src)
    checks.string(data["scenario"], "scenario", src)
    scenario = (path.parent / data["scenario"]).resolve()
    if not scenario.exists():
        raise ConfigError("scenario", f"no such folder: {scenario}", src)
    if "duration_s" not in data:
        raise ConfigError("duration_s", "missing", src)
    duration = checks.number(data["duration_s"], "duration_s", src, lo=0.0, lo_open=True, hi=1e6)
    mode = checks.string(data.get("mode", "virtual_coupling"), "mode", src, MODES)
    n_convoys = checks.number(
        data.get("n_convoys", 30), "n_convoys", src, lo=1, hi=10_000, integer=True
    )
    n_trains = None
    if "n_trains" in data:
        if "n_convoys" in data:
            raise ConfigError("n_trains", "give n_convoys or n_trains, not both", src)
        n_trains = checks.number(data["n_trains"], "n_trains", src, lo=1, hi=100_000, integer=True)
    min_passes = checks.number(
        data.get("min_passes", 10), "min_passes", src, lo=2, hi=100_000, integer=True
    )
    warmup = None
    if "warmup_s" in data:
        warmup = checks.number(data["warmup_s"], "warmup_s", src, lo=0.0, hi=1e6)
        if warmup >= duration:
            raise ConfigError(
                "warmup_s",
                f"must be below duration_s ({duration:g} s), got {warmup:g}: no pass would count",
                src,
            )
    theory = data.get("theory", True)
    if not isinstance(theory, bool):
        raise ConfigError("theory", f"must be true or false, got {checks.describe(theory)}", src)
    grid = data.get("grid")
    if grid is None:
        raise ConfigError("grid", "missing: a table of parameter = [values]", src)
    checks.table(grid, "grid", src, "a table of parameter = [values]")
    if not grid:
        raise ConfigError("grid", "empty: give at least one parameter = [values]", src)
    checks.check_keys(grid, GRID_KEYS, "grid.", src, "parameter")
    for key, values in grid.items():
        if not isinstance(values, list) or not values:
            raise ConfigError(
                f"grid.{key}",
                f"must be a non-empty list of values, got {checks.describe(values)}",
                src,
            )
        kind, rng = GRID_KEYS[key], GRID_RANGES[key]
        for i, v in enumerate(values):
            name = f"grid.{key}[{i}]"
            if kind is str:
                checks.string(v, name, src, rng)
            else:
                lo, lo_open, hi = rng
                checks.number(v, name, src, lo=lo, lo_open=lo_open, hi=hi, integer=kind is int)
        if len(set(values)) != len(values):
            raise ConfigError(f"grid.{key}", f"has a value twice ({values})", src)
    return {
        "scenario": str(scenario),
        "duration_s": duration,
        "mode": mode,
        "n_convoys": n_convoys,
        "n_trains": None if n_trains is None else int(n_trains),
        "min_passes": int(min_passes),
        "warmup_s": warmup,
        "theory": theory,
        "grid": grid,
        "source": src,
    }


def grid_points(spec: dict) -> list[dict]:
    keys = sorted(spec["grid"])
    points = []
    for combo in itertools.product(*(spec["grid"][k] for k in keys)):
        p = {
            "mode": spec["mode"],
            "duration_s": spec["duration_s"],
            "n_convoys": None if spec.get("n_trains") else spec["n_convoys"],
            "n_trains": spec.get("n_trains"),
            "min_passes": spec.get("min_passes", 10),
            "warmup_s": spec.get("warmup_s"),
            "theory": spec.get("theory", True),
            **dict(zip(keys, combo, strict=True)),
        }
        p["run_id"] = run_id(p)
        points.append(p)
    return points


def run_id(point: dict) -> str:
    """Stable id of a parameter set (resume matches runs by it)."""
    body = json.dumps({k: v for k, v in point.items() if k != "run_id"}, sort_keys=True)
    return hashlib.sha1(body.encode()).hexdigest()[:12]


def _convoys_of(base, point: dict) -> int:
    """Convoys of a point: ``n_convoys``, or enough convoys for ``n_trains`` trains."""
    if point.get("n_trains"):
        size = int(point.get("convoy_size", len(base.convoys[0])))
        return -(-int(point["n_trains"]) // size)
    return int(point.get("n_convoys", 30))


def point_scenario(base, point: dict, folder: Path) -> Path:
    """Write the scenario of one grid point (built from the loaded ``base``) into ``folder``."""
    from dataclasses import replace

    from .capacity import station_policy_for, write_saturated_scenario

    controller = {k: point[k] for k in ("d0_m", "eps_c_s", "class_k") if k in point}
    if "station_policy" in point:
        base = replace(base, station_policy=point["station_policy"])
    elif point.get("platforms") in ("train", "convoy"):
        size = int(point.get("convoy_size", len(base.convoys[0])))
        base = replace(base, station_policy=station_policy_for(point["platforms"], size))
    return write_saturated_scenario(
        base,
        folder,
        point["mode"],
        _convoys_of(base, point),
        convoy_size=int(point["convoy_size"]) if "convoy_size" in point else None,
        duration_s=float(point["duration_s"]),
        controller_overrides=controller,
        delays_tau_s=float(point.get("tau_s", 0.0)) or None,
        headway_s=float(point.get("headway_s", 0.0)) or None,
        platforms=point.get("platforms"),
    )


def point_sumo_args(point: dict) -> list[str]:
    """SUMO options of a point: its mode's signalling (``signalling`` applies to VC only)."""
    from .capacity import sumo_signalling_args

    return sumo_signalling_args(point["mode"], point.get("signalling", "fixed_block"))


def check_points(spec: dict) -> list[dict]:
    """The grid's points, each checked: its scenario is generated in a temporary folder and
    loaded (no SUMO). A bad point raises a :class:`ConfigError` naming the spec file, the grid
    field when the problem is one parameter's, and the point."""
    from ..config import load_scenario

    base = load_scenario(spec["scenario"])
    points = grid_points(spec)
    with tempfile.TemporaryDirectory(prefix="vc_sweep_check_") as tmp:
        for p in points:
            desc = ", ".join(f"{k}={p[k]}" for k in sorted(spec["grid"]))
            try:
                point_sumo_args(p)
                folder = point_scenario(base, p, Path(tmp) / p["run_id"])
            except ConfigError as err:  # cannot be generated, e.g. convoy_size too long
                if err.field in spec["grid"]:
                    field, problem = f"grid.{err.field}", err.problem
                else:
                    field, problem = "grid", f"{err.field}: {err.problem}"
                raise ConfigError(
                    field, f"at grid point {desc}: {problem}", spec["source"]
                ) from None
            try:
                load_scenario(folder)
            except ConfigError as err:
                where = Path(err.source).name if err.source else "scenario"
                raise ConfigError(
                    "grid",
                    f"at grid point {desc}: its scenario does not load "
                    f"({where}: {err.field}: {err.problem})",
                    spec["source"],
                ) from None
    return points


def run_point(scenario_path: str, point: dict, work_dir: str) -> dict:
    """One run of the grid (call in a fresh process: libsumo runs one simulation per process).

    Its metrics are the line's steady-state capacity at the bottleneck station
    (:func:`vc_traci.studies.compare.measure`) and, unless the spec sets ``theory = false``,
    the theoretical bottleneck rate (:mod:`vc_traci.studies.theory`)."""
    from ..config import load_scenario
    from . import theory
    from .capacity import run_mode
    from .compare import measure, name_tied_bottleneck

    folder = point_scenario(load_scenario(scenario_path), point, Path(work_dir) / "scenario")
    out = Path(work_dir) / "out"
    run_mode(str(folder), str(out), point["mode"], point.get("signalling", "fixed_block"))
    stations, cap, warm, s = measure(
        out, point["mode"], int(point.get("min_passes", 10)), point.get("warmup_s")
    )
    th = None
    if point.get("theory", True):
        signalling = point.get("signalling", "fixed_block")
        th = theory.bottleneck(theory.station_headways(folder, point["mode"], signalling))
    cap = name_tied_bottleneck(cap, stations, th)
    b = next((st for st in stations if st["station"] == cap["bottleneck"]), {})
    sim = cap["trains_per_h"]
    return {
        "bottleneck": cap["bottleneck"],
        "bottleneck_kind": cap["bottleneck_kind"],
        "trains_per_h": sim,
        "convoys_per_h": cap["convoys_per_h"],
        "passes": cap["passes"],
        "reliable": cap["reliable"],
        "warmup_s": warm,
        "window_s": cap["window_s"],
        "theory_trains_per_h": th["trains_per_h"] if th else None,
        "sim_over_theory": sim / th["trains_per_h"] if th and sim else None,
        "mean_within_convoy_headway_s": b.get("mean_within_convoy_headway_s"),
        "mean_between_convoy_headway_s": b.get("mean_between_convoy_headway_s"),
        "min_rbd_margin_m": s["min_rbd_margin_m"],
        "collisions": s["collisions"],
        "infeasible_steps": s["infeasible_steps"],
        "energy_kwh_per_train_km": (s.get("energy") or {}).get("net_kwh_per_train_km"),
        "wall_s": s["wall_s"],
        "sim_s": s["sim_s"],
    }


def run_point_isolated(scenario_path: str, point: dict) -> dict:
    """``run_point`` in a child interpreter (works inside daemonic Dask workers too). The child
    ends itself when this process dies (a killed Dask worker leaves no orphan run behind)."""
    # The child removes the folder itself (see the end of this module).
    with tempfile.TemporaryDirectory(prefix="vc_sweep_", ignore_cleanup_errors=True) as work:
        return run_json_child(
            "vc_traci.studies.sweep",
            [scenario_path, json.dumps(point), work],
            f"run {point['run_id']}",
        )


def read_results(path: Path) -> list[dict]:
    """Rows of results.csv; a half-written last line (killed sweep) is ignored."""
    if not path.is_file():
        return []
    with open(path, newline="") as fh:
        reader = csv.DictReader(fh)
        rows = [r for r in reader if None not in r.values() and r.get("run_id")]
    return rows


class ResultsFile:
    """Appends one CSV row per finished run, flushed and fsynced at once."""

    def __init__(self, path: Path, columns: list[str]):
        self.path, self.columns = path, columns
        existing = read_results(path)
        if path.is_file():
            with open(path, newline="") as fh:
                header = next(csv.reader(fh), None)
            if header and header != columns:
                raise ConfigError(
                    "results.csv", f"columns differ from this spec's ({header})", str(path)
                )
            self._repair(existing)
        else:
            self._write_rows([])

    def _repair(self, rows: list[dict]) -> None:
        """Rewrite the file without a torn last line (atomically), keeping every whole row."""
        from .. import atomic

        with atomic.atomic_path(self.path) as tmp, open(tmp, "w", newline="") as fh:
            w = csv.DictWriter(fh, self.columns)
            w.writeheader()
            w.writerows(rows)

    def _write_rows(self, rows):
        self._repair(rows)

    def append(self, row: dict) -> None:
        with open(self.path, "a", newline="") as fh:
            csv.DictWriter(fh, self.columns).writerow(row)
            fh.flush()
            os.fsync(fh.fileno())


def run_sweep(
    spec_path: str | Path,
    out_dir: str | Path,
    workers: int = 1,
    scheduler: str | None = None,
    progress: bool = True,
) -> dict:
    """Run every grid point not yet in ``out_dir/results.csv``; return counts and timing.

    The whole grid is checked first (:func:`check_points`): a bad point raises before anything
    is written. On a Dask cluster a run lost with its worker (``KilledWorker``, once Dask's own
    ``allowed-failures`` retries are used up) is submitted again, up to ``MAX_RESUBMITS`` times;
    ``resubmitted`` counts those.
    """
    import time

    spec = load_spec(spec_path)
    points = check_points(spec)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    params = PARAMS + [k for k in sorted(spec["grid"]) if k not in PARAMS]
    results = ResultsFile(out_dir / "results.csv", params + METRICS)
    done = {r["run_id"] for r in read_results(results.path)}
    todo = [p for p in points if p["run_id"] not in done]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(points), initial=len(points) - len(todo), desc="sweep", unit="run")
    t0 = time.perf_counter()
    failures = []
    resubmitted = 0

    def finish(point, metrics):
        if point["run_id"] in done:  # never two rows for one run
            return
        done.add(point["run_id"])
        results.append({**{k: point.get(k) for k in params}, **metrics})
        if bar is not None:
            bar.update(1)

    if scheduler:
        try:
            from dask.distributed import Client, KilledWorker
            from dask.distributed import as_completed as dask_completed
        except ImportError:
            raise ConfigError(
                "--scheduler", "needs dask.distributed: pip install 'vc_traci[dask]'"
            ) from None
        with Client(scheduler) as client:
            futures, lost = {}, {}
            pending = dask_completed()

            def submit(p):
                fut = client.submit(run_point_isolated, spec["scenario"], p, pure=False)
                futures[fut] = p
                pending.add(fut)

            for p in todo:
                submit(p)
            for fut in pending:
                p = futures.pop(fut)
                try:
                    metrics = fut.result()
                except KilledWorker:
                    lost[p["run_id"]] = lost.get(p["run_id"], 0) + 1
                    if lost[p["run_id"]] > MAX_RESUBMITS:
                        failures.append(
                            f"run {p['run_id']} lost: its worker died {lost[p['run_id']]} times"
                        )
                    else:
                        resubmitted += 1
                        submit(p)
                    continue
                except VcTraciError as err:
                    failures.append(str(err))
                    continue
                finish(p, metrics)
    else:
        with ThreadPoolExecutor(max_workers=max(workers, 1)) as pool:
            futures = {pool.submit(run_point_isolated, spec["scenario"], p): p for p in todo}
            for fut in as_completed(futures):
                try:
                    finish(futures[fut], fut.result())
                except VcTraciError as err:
                    failures.append(str(err))
    if bar is not None:
        bar.close()
    from analysis.sweep_plots import plot_sweep

    plot_sweep(out_dir)
    return {
        "runs": len(points),
        "skipped": len(points) - len(todo),
        "ran": len(todo),
        "failed": failures,
        "resubmitted": resubmitted,
        "wall_s": time.perf_counter() - t0,
    }


if __name__ == "__main__":  # child entry point of run_point_isolated
    from ..errors import VcTraciError as _E

    # The child owns its work folder: it removes it when done, or when its parent (a sweep or
    # a Dask worker) dies mid-run; a parent killed after the run cannot leave it behind.
    work = sys.argv[3]
    try:
        exit_with_parent(cleanup=work)  # inside: its SystemExit may come at once
        metrics = run_point(sys.argv[1], json.loads(sys.argv[2]), work)
    except _E as err:
        print(f"error: {err}", file=sys.stderr)
        sys.exit(2)
    finally:
        import shutil

        shutil.rmtree(work, ignore_errors=True)
    print(json.dumps(metrics))
