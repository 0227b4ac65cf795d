"""Command line: parses arguments and calls library functions, nothing else.

Errors the user can fix (bad files, bad parameters) print one line and exit with code 2.
"""

from __future__ import annotations

import argparse
import sys

from .errors import VcTraciError


def _add_controller_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--backend",
        choices=("exact", "osqp"),
        default="exact",
        help="QP backend (default: exact closed form)",
    )
    p.add_argument(
        "--class-k",
        choices=("square", "signed_square", "linear"),
        default="square",
        help="class-K function alpha (default: square, as in the paper)",
    )
    p.add_argument("--class-k-gain", type=float, default=1.0, help="gain k of alpha (default 1)")


def _cmd_paper(args) -> int:
    from .barriers import ClassK
    from .controller import ControllerParams
    from .paper import format_table, run_paper

    controller = ControllerParams(
        class_k=ClassK(args.class_k, args.class_k_gain), backend=args.backend
    )
    summaries = run_paper(args.out, controller, dt_s=args.dt)
    print(format_table(summaries))
    print(
        f"outputs in {args.out}/<case>/ (trajectory.csv, summary.json, velocity/spacing/force.png)"
    )
    return 0


def _cmd_bench(args) -> int:
    from .bench import bench_json, format_bench, run_bench

    sizes = tuple(args.sizes) if args.sizes else None
    results = (
        run_bench(sizes, steps=args.steps, repeats=args.repeats)
        if sizes
        else run_bench(steps=args.steps, repeats=args.repeats)
    )
    print(format_bench(results))
    if args.json:
        print(bench_json(results))
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m vc_traci",
        description="Virtually coupled trains under a HOCBF controller, with Eclipse SUMO.",
    )
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("paper", help="reproduce the paper's case study (nominal and delay)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--dt", type=float, default=0.02, help="step length [s] (default 0.02)")
    _add_controller_args(p)
    p.set_defaults(func=_cmd_paper)

    p = sub.add_parser("bench", help="controller cost per follower-step, exact vs osqp")
    p.add_argument("--json", action="store_true", help="print a JSON line last")
    p.add_argument(
        "--sizes", type=int, nargs="+", help="follower counts (default 2 100 1000 10000)"
    )
    p.add_argument("--steps", type=int, default=500, help="control steps per measurement")
    p.add_argument("--repeats", type=int, default=3, help="best of this many runs")
    p.set_defaults(func=_cmd_bench)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except VcTraciError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
