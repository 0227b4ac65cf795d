"""The ``safety-table`` command: the true RBD margin of each formulation at several steps.

Rows: the paper's two cases (standalone) and a SUMO scenario (metro_line), at dt = 0.02, 0.1 and
0.2 s, for the paper's formulation (alpha = b^2), the paper's with alpha = b|b|, and the
discrete-time formulation (:mod:`vc_traci.discrete_barriers`). Margin = true gap - safe gap (5)
over every follower and step; collisions = a true gap below 0 (standalone) or SUMO's own
collision output. Fault scenarios (several delays, random delays, loss, a delay longer than
tau_max) run with the discrete formulation and are reported in ``faults.csv``.
"""

from __future__ import annotations

import json
import sys
from dataclasses import replace
from pathlib import Path

import pandas as pd

from . import atomic
from .barriers import ClassK
from .channel import CombinedDelays, DelayEpisode, DelayEpisodes, RandomDelays
from .controller import ControllerParams
from .isolation import run_json_child
from .paper import PAPER_CASES
from .standalone import LeaderProfile, simulate_convoys
from .train import TrainParams

DTS = (0.02, 0.1, 0.2)
FORMULATIONS = {
    "paper": {"formulation": "paper", "class_k": "square"},
    "paper_signed_square": {"formulation": "paper", "class_k": "signed_square"},
    "discrete": {"formulation": "discrete", "class_k": "square"},
}
COLUMNS = ["scenario", "dt", "formulation", "min_rbd_margin_m", "collisions", "infeasible_steps"]


def controller_for(base: ControllerParams, formulation: str) -> ControllerParams:
    f = FORMULATIONS[formulation]
    return replace(base, formulation=f["formulation"], class_k=ClassK(f["class_k"]))


def paper_row(case: str, dt: float, formulation: str) -> dict:
    r = simulate_convoys(
        [TrainParams()] * 3,
        controller_for(ControllerParams(), formulation),
        dt_s=dt,
        duration_s=200.0,
        delays=DelayEpisodes(PAPER_CASES[case]),
        record=False,
    )
    followers = r.is_follower
    return {
        "scenario": f"paper_{case}",
        "dt": dt,
        "formulation": formulation,
        "min_rbd_margin_m": float(r.min_margin_m[followers].min()),
        "collisions": int(r.collisions.sum()),
        "infeasible_steps": int(r.infeasible_steps.sum()),
    }


def sumo_row(scenario_path: str, dt: float, formulation: str) -> dict:
    """One SUMO run in a child interpreter (libsumo: one simulation per process)."""
    s = run_json_child(
        "vc_traci.safety",
        [scenario_path, repr(dt), formulation],
        f"{scenario_path} at dt {dt} ({formulation})",
    )
    return {
        "scenario": Path(scenario_path).name,
        "dt": dt,
        "formulation": formulation,
        "min_rbd_margin_m": s["min_rbd_margin_m"],
        "collisions": s["collisions"],
        "infeasible_steps": s["infeasible_steps"],
    }


def _sumo_child(scenario_path: str, dt: float, formulation: str) -> dict:
    import tempfile

    from .config import load_scenario
    from .sumo.runner import run_scenario

    s = load_scenario(scenario_path)
    s = replace(s, step_length_s=dt, controller=controller_for(s.controller, formulation))
    with tempfile.TemporaryDirectory() as out:
        return run_scenario(
            s, out, progress=False, extra_sumo_args=["--no-warnings", "true"]
        ).summary


FAULTS = {
    "several_delays": lambda n: DelayEpisodes(
        [
            DelayEpisode(j, t, tau, t + 40.0)
            for j in range(n)
            for t, tau in ((20.0, 0.2), (70.0, 0.4), (130.0, 0.3))
        ]
    ),
    "random_delays": lambda n: RandomDelays(0.4, 0.0, seed=1),
    "packet_loss_20pct": lambda n: RandomDelays(0.0, 0.2, seed=2),
    "long_delay_3s": lambda n: DelayEpisodes([DelayEpisode(j, 90.0, 3.0, 125.0) for j in range(n)]),
    "all_faults": lambda n: CombinedDelays(
        [
            RandomDelays(0.4, 0.1, seed=3),
            DelayEpisodes([DelayEpisode(j, 95.0, 2.0, 130.0) for j in range(n)]),
        ]
    ),
}


def fault_rows(dt: float = 0.1, formulation: str = "discrete") -> list[dict]:
    rows = []
    for name, make in FAULTS.items():
        r = simulate_convoys(
            [TrainParams()] * 3,
            controller_for(ControllerParams(), formulation),
            dt_s=dt,
            duration_s=200.0,
            leader=LeaderProfile(),
            delays=make(2),
            record=False,
        )
        followers = r.is_follower
        rows.append(
            {
                "fault": name,
                "dt": dt,
                "formulation": formulation,
                "min_rbd_margin_m": float(r.min_margin_m[followers].min()),
                "collisions": int(r.collisions.sum()),
                "infeasible_steps": int(r.infeasible_steps.sum()),
            }
        )
    return rows


def safety_table(
    out_dir: str | Path,
    scenario: str | Path | None = "sumo_scenarios/metro_line",
    dts=DTS,
    formulations=tuple(FORMULATIONS),
    progress: bool = True,
):
    """Write ``safety.csv`` and ``faults.csv`` into ``out_dir``; return both tables."""
    jobs = [("paper", case, dt, f) for case in PAPER_CASES for dt in dts for f in formulations]
    if scenario is not None:
        jobs += [("sumo", str(scenario), dt, f) for dt in dts for f in formulations]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(jobs), desc="safety", unit="run")
    rows = []
    for kind, what, dt, f in jobs:
        rows.append(paper_row(what, dt, f) if kind == "paper" else sumo_row(what, dt, f))
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    table = pd.DataFrame(rows, columns=COLUMNS)
    faults = pd.DataFrame(fault_rows())
    out_dir = Path(out_dir)
    atomic.write_csv(out_dir / "faults.csv", faults)
    atomic.write_csv(out_dir / "safety.csv", table)
    return table, faults


if __name__ == "__main__":  # child entry point of sumo_row
    print(json.dumps(_sumo_child(sys.argv[1], float(sys.argv[2]), sys.argv[3])))
