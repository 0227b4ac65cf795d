"""Benchmark: wall time of a VC run against the ``--no-vc`` baseline on the same scenario.

Runs alternate (vc, no-vc, vc, ...) in child processes (libsumo allows one simulation per
process), without progress bars, and report the median ratio: a noisy machine slows both.
"""

from __future__ import annotations

import json
import statistics
import sys
import tempfile

from .isolation import run_json_child


def _child(scenario: str, out: str, mode: str, end: str) -> dict:
    """One timed run (in the child interpreter)."""
    import dataclasses

    from ..config import load_scenario
    from ..sumo.runner import run_scenario

    s = load_scenario(scenario)
    if end != "none":
        s = dataclasses.replace(s, end_s=float(end))
    r = run_scenario(
        s, out, vc=mode == "vc", progress=False, extra_sumo_args=["--no-warnings", "true"]
    )
    return {"wall_s": r.summary["wall_s"], "sim_s": r.summary["sim_s"]}


def _one(scenario: str, vc: bool, end_s) -> dict:
    with tempfile.TemporaryDirectory() as out:
        args = [scenario, out, "vc" if vc else "novc", "none" if end_s is None else repr(end_s)]
        return run_json_child("vc_traci.studies.bench_sumo", args, "benchmark run")


def run_ratio_bench(scenario: str, repeats: int = 3, end_s=None) -> dict:
    vc, base = [], []
    for _ in range(repeats):
        vc.append(_one(scenario, True, end_s)["wall_s"])
        base.append(_one(scenario, False, end_s)["wall_s"])
    ratios = [a / b for a, b in zip(vc, base, strict=False)]
    return {
        "vc_wall_s": vc,
        "no_vc_wall_s": base,
        "ratios": ratios,
        "median_ratio": statistics.median(ratios),
    }


def format_ratio(r: dict) -> str:
    lines = [f"{'pair':>4} {'vc wall s':>10} {'no-vc wall s':>13} {'ratio':>6}"]
    for i, (a, b, q) in enumerate(
        zip(r["vc_wall_s"], r["no_vc_wall_s"], r["ratios"], strict=False)
    ):
        lines.append(f"{i:4d} {a:10.2f} {b:13.2f} {q:6.2f}")
    lines.append(f"median ratio vc / no-vc = {r['median_ratio']:.2f} (target <= 1.5)")
    return "\n".join(lines)


if __name__ == "__main__":  # child entry point of _one
    print(json.dumps(_child(*sys.argv[1:5])))
