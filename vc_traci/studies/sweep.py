"""Capacity studies over a parameter grid, each run in its own process, resumable.

Spec (TOML)::

    scenario = "sumo_scenarios/metro_line"   # relative to the spec file
    duration_s = 1800.0
    mode = "virtual_coupling"                 # or fixed_block, moving_block
    n_convoys = 30                            # saturation: convoys queued at the origin
    [grid]                                    # every combination is one run
    convoy_size = [2, 3, 4]
    tau_s = [0.0, 0.4]
    d0_m = [10.0]
    eps_c_s = [5.0]
    headway_s = [0.0]                         # 0: saturated; > 0: one convoy every headway_s
    station_policy = ["convoy", "sequential"]
    signalling = ["fixed_block"]             # between VC convoys; or "moving_block"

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
from .isolation import run_json_child

GRID_KEYS = {
    "convoy_size": int,
    "tau_s": float,
    "d0_m": float,
    "eps_c_s": float,
    "headway_s": float,
    "station_policy": str,
    "class_k": str,
    "n_convoys": int,
    "signalling": str,
}
# Each grid value: (low, low excluded, high) for numbers, the choices for strings.
GRID_RANGES = {
    "convoy_size": (2, False, 100),
    "tau_s": (0.0, False, checks.MAX_TIME_S),
    "d0_m": (0.0, True, 1e4),
    "eps_c_s": (0.0, True, 1e4),
    "headway_s": (0.0, False, 1e6),
    "n_convoys": (1, False, 10_000),
    "station_policy": STATION_POLICIES,
    "class_k": ("square", "signed_square", "linear"),
    "signalling": ("fixed_block", "moving_block"),
}
METRICS = [
    "trains_per_h",
    "convoys_per_h",
    "min_headway_s",
    "mean_headway_s",
    "min_rbd_margin_m",
    "collisions",
    "infeasible_steps",
    "wall_s",
    "sim_s",
]
SPEC_KEYS = {"scenario", "duration_s", "mode", "n_convoys", "grid"}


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
    from .capacity import MODES

    mode = checks.string(data.get("mode", "virtual_coupling"), "mode", src, MODES)
    n_convoys = checks.number(
        data.get("n_convoys", 30), "n_convoys", src, lo=1, hi=10_000, integer=True
    )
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
            "n_convoys": spec["n_convoys"],
            **dict(zip(keys, combo, strict=True)),
        }
        p["run_id"] = run_id(p)
        points.append(p)
    return points


def run_id(point: dict) -> str:
    """Stable id of a parameter set (resume matches runs by it)."""
    body = json.dumps({k: v for k, v in point.items() if k != "run_id"}, sort_keys=True)
    return hashlib.sha1(body.encode()).hexdigest()[:12]


def run_point(scenario_path: str, point: dict, work_dir: str) -> dict:
    """One run of the grid (call in a fresh process: libsumo runs one simulation per process)."""
    from dataclasses import replace

    from ..config import load_scenario
    from ..sumo.runner import run_scenario
    from .capacity import sumo_signalling_args, write_saturated_scenario

    base = load_scenario(scenario_path)
    controller = {k: point[k] for k in ("d0_m", "eps_c_s", "class_k") if k in point}
    if "station_policy" in point:
        base = replace(base, station_policy=point["station_policy"])
    folder = write_saturated_scenario(
        base,
        Path(work_dir) / "scenario",
        point["mode"],
        int(point.get("n_convoys", 30)),
        convoy_size=int(point["convoy_size"]) if "convoy_size" in point else None,
        duration_s=float(point["duration_s"]),
        controller_overrides=controller,
        delays_tau_s=float(point.get("tau_s", 0.0)) or None,
        headway_s=float(point.get("headway_s", 0.0)) or None,
    )
    scenario = load_scenario(folder)
    extra = sumo_signalling_args(point["mode"], point.get("signalling", "fixed_block"))
    result = run_scenario(
        scenario,
        Path(work_dir) / "out",
        vc=point["mode"] == "virtual_coupling",
        progress=False,
        extra_sumo_args=extra + ["--no-warnings", "true"],
    )
    s = result.summary
    stations = [st for st in s["stations"] if st["trains_per_h"] is not None]

    def mean(key):
        vals = [st[key] for st in stations if st[key] is not None]
        return sum(vals) / len(vals) if vals else None

    return {
        "trains_per_h": mean("trains_per_h"),
        "convoys_per_h": mean("convoys_per_h"),
        "min_headway_s": min(
            (st["min_headway_s"] for st in stations if st["min_headway_s"] is not None),
            default=None,
        ),
        "mean_headway_s": mean("mean_headway_s"),
        "min_rbd_margin_m": s["min_rbd_margin_m"],
        "collisions": s["collisions"],
        "infeasible_steps": s["infeasible_steps"],
        "wall_s": s["wall_s"],
        "sim_s": s["sim_s"],
    }


def run_point_isolated(scenario_path: str, point: dict) -> dict:
    """``run_point`` in a child interpreter (works inside daemonic Dask workers too)."""
    with tempfile.TemporaryDirectory(prefix="vc_sweep_") as work:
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
    """Run every grid point not yet in ``out_dir/results.csv``; return counts and timing."""
    import time

    spec = load_spec(spec_path)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    points = grid_points(spec)
    params = ["run_id", "mode", "duration_s", "n_convoys"] + sorted(spec["grid"])
    results = ResultsFile(out_dir / "results.csv", params + METRICS)
    done = {r["run_id"] for r in read_results(results.path)}
    todo = [p for p in points if p["run_id"] not in done]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(points), initial=len(points) - len(todo), desc="sweep", unit="run")
    t0 = time.perf_counter()
    failures = []

    def finish(point, metrics):
        results.append({**{k: point.get(k) for k in params}, **metrics})
        if bar is not None:
            bar.update(1)

    if scheduler:
        try:
            from dask.distributed import Client
            from dask.distributed import as_completed as dask_completed
        except ImportError:
            raise ConfigError(
                "--scheduler", "needs dask.distributed: pip install 'vc_traci[dask]'"
            ) from None
        client = Client(scheduler)
        futures = {
            client.submit(run_point_isolated, spec["scenario"], p, pure=False): p for p in todo
        }
        for fut in dask_completed(futures):
            try:
                finish(futures[fut], fut.result())
            except VcTraciError as err:
                failures.append(str(err))
        client.close()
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
        "wall_s": time.perf_counter() - t0,
    }


if __name__ == "__main__":  # child entry point of run_point_isolated
    from ..errors import VcTraciError as _E

    try:
        print(json.dumps(run_point(sys.argv[1], json.loads(sys.argv[2]), sys.argv[3])))
    except _E as err:
        print(f"error: {err}", file=sys.stderr)
        sys.exit(2)
