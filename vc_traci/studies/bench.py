"""Benchmark: controller cost per follower-step of the ``exact`` and ``osqp`` backends.

The batch is ``n`` followers in n/2 convoys of 3 trains (the paper's formation), leaders on the
paper's profile with staggered start times so that followers are in different phases (and
different constraints are active). Timed: reference (13) + HOCBF bounds (18)/(21) + QP (22) for
the whole batch, divided by followers and steps. Both backends run the same states in one
process, so their ratio is meaningful even on a noisy machine.
"""

from __future__ import annotations

import json

import numpy as np

from ..control.controller import ControllerParams
from ..control.train import TrainParams
from ..standalone import LeaderProfile, simulate_convoys

PAPER_STEP_US = 2800.0  # paper: 2.8 ms per control step and follower (MATLAB quadprog + ode45)
SIZES = (2, 100, 1_000, 10_000)


def bench_backend(
    backend: str, n_followers: int, steps: int = 500, dt_s: float = 0.02, seed: int = 0
) -> float:
    """Mean controller microseconds per follower-step."""
    n_convoys = max(n_followers // 2, 1)
    rng = np.random.default_rng(seed)
    # Leader profiles at random phases: a leader started at -s is already s seconds into it.
    start = -rng.uniform(0.0, LeaderProfile().brake_start_s, n_convoys)
    result = simulate_convoys(
        [TrainParams()] * 3,
        ControllerParams(backend=backend),
        dt_s=dt_s,
        duration_s=steps * dt_s,
        n_convoys=n_convoys,
        leader_start_s=start,
        record=False,
    )
    return result.mean_step_us


def run_bench(sizes=SIZES, steps: int = 500, repeats: int = 3) -> dict[str, dict[str, float]]:
    """Best of ``repeats`` for each backend and size, alternating backends within a repeat."""
    best = {b: {str(n): float("inf") for n in sizes} for b in ("exact", "osqp")}
    for _ in range(repeats):
        for n in sizes:
            for backend in ("exact", "osqp"):
                us = bench_backend(backend, n, steps)
                best[backend][str(n)] = min(best[backend][str(n)], us)
    return best


def format_bench(results: dict[str, dict[str, float]]) -> str:
    lines = [
        f"{'followers':>9} {'exact us':>10} {'osqp us':>10} {'osqp/exact':>10} "
        f"{'paper us':>9} {'paper/exact':>11}"
    ]
    for n, exact in results["exact"].items():
        osqp_us = results["osqp"][n]
        lines.append(
            f"{int(n):9d} {exact:10.3f} {osqp_us:10.3f} {osqp_us / exact:10.1f} "
            f"{PAPER_STEP_US:9.0f} {PAPER_STEP_US / exact:11.0f}"
        )
    lines.append(
        "us = microseconds per follower per control step (reference + HOCBF bounds + QP);"
        " best of repeats"
    )
    return "\n".join(lines)


def bench_json(results) -> str:
    return json.dumps(results)
