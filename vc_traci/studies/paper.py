"""The paper's case study (Section IV): 3 trains, Table I, nominal and delay cases."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import atomic
from ..control.channel import DelayEpisode, DelayEpisodes
from ..control.controller import ControllerParams
from ..control.train import TrainParams
from ..outputs import rounded
from ..standalone import LeaderProfile, SimulationResult, simulate_convoys

# Delay case: tau = tau_max = 0.4 s on link 0->1 (link index 0) from t' = 50 s to t'' = 120 s.
PAPER_CASES: dict[str, tuple[DelayEpisode, ...]] = {
    "nominal": (),
    "delay": (DelayEpisode(link=0, start_s=50.0, tau_s=0.4, end_s=120.0),),
}


def summarize(result: SimulationResult) -> dict:
    """Per follower: margin = gap - safe_gap [m] extremes, final and max gap, infeasible steps."""
    cols = result.columns
    followers = {}
    for j, label in enumerate(result.train_labels):
        gap = cols["gap"][:, j]
        if np.isnan(gap).all():
            continue  # a leader
        margin = gap - cols["safe_gap"][:, j]
        followers[label] = {
            "min_margin": float(np.min(margin)),
            "max_margin": float(np.max(margin)),
            "final_gap": float(gap[-1]),
            "max_gap": float(np.max(gap)),
            "infeasible_steps": int(result.infeasible_steps[j]),
        }
    return {"followers": followers, "mean_step_us": result.mean_step_us}


def run_case(
    case: str,
    controller: ControllerParams,
    dt_s: float = 0.02,
    duration_s: float = 200.0,
    leader: LeaderProfile | None = None,
) -> SimulationResult:
    return simulate_convoys(
        [TrainParams()] * 3,
        controller,
        dt_s=dt_s,
        duration_s=duration_s,
        leader=leader,
        delays=DelayEpisodes(PAPER_CASES[case]),
    )


def run_paper(
    out_dir: str | Path,
    controller: ControllerParams | None = None,
    dt_s: float = 0.02,
    duration_s: float = 200.0,
    cases=tuple(PAPER_CASES),
    plots: bool = True,
) -> dict[str, dict]:
    """Run the paper's cases, write ``out_dir/<case>/`` outputs, return the summaries."""
    from analysis.convoy_plots import plot_convoy

    controller = controller or ControllerParams()
    out_dir = Path(out_dir)
    summaries = {}
    for case in cases:
        result = run_case(case, controller, dt_s, duration_s)
        case_dir = out_dir / case
        atomic.write_csv(case_dir / "trajectory.csv", rounded(result.trajectory()))
        if plots:
            plot_convoy(result.trajectory(), case_dir, title=f"({case})")
        summary = summarize(result)
        summary["settings"] = {
            "case": case,
            "dt_s": dt_s,
            "duration_s": duration_s,
            "d0_m": controller.d0_m,
            "eps_c_s": controller.eps_c_s,
            "class_k": controller.class_k.kind,
            "backend": controller.backend,
        }
        atomic.write_json(case_dir / "summary.json", summary)  # last: marks the case finished
        summaries[case] = summary
    return summaries


def format_table(summaries: dict[str, dict]) -> str:
    lines = [
        f"{'case':8} {'train':>5} {'min margin':>11} {'max margin':>11} {'final gap':>10}"
        f" {'max gap':>9} {'infeasible':>10} {'us/step':>8}"
    ]
    for case, s in summaries.items():
        for train, f in s["followers"].items():
            lines.append(
                f"{case:8} {train:>5} {f['min_margin']:10.3f}m {f['max_margin']:10.3f}m "
                f"{f['final_gap']:9.3f}m {f['max_gap']:8.2f}m {f['infeasible_steps']:10d} "
                f"{s['mean_step_us']:8.1f}"
            )
    lines.append(
        "margin = gap - safe gap (RBD); us/step = controller time per follower per step "
        "(paper: 2800 us, MATLAB quadprog)"
    )
    return "\n".join(lines)
