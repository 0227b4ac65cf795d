"""Command line: parses arguments and calls library functions, nothing else.

Errors the user can fix (bad files, bad parameters) print one line and exit with code 2.
``run`` exits with code 3 when it stopped on a deadlock and 130 when interrupted (SIGINT,
SIGTERM; its partial result is kept).
"""

from __future__ import annotations

import argparse
import math
import sys

from .errors import VcTraciError
from .outputs import OUTPUT_FORMATS

MAX_STEPS = 10_000_000  # a run of more steps than this is refused (memory and time)
EXIT_DEADLOCK = 3  # run: stopped because no train moved for deadlock_after_s
EXIT_INTERRUPTED = 130  # run: SIGINT or SIGTERM (partial result kept)
PAPER_DURATION_S = 200.0  # paper.run_paper's case length


class _DefaultsFormatter(argparse.HelpFormatter):
    """Shows an option's default in its help unless it has none (None, False) or the help
    already says it."""

    def _get_help_string(self, action):
        text = action.help or ""
        if "default" in text or action.default in (None, False, argparse.SUPPRESS):
            return text
        if action.option_strings or action.nargs in ("?", "*"):
            return text + " (default: %(default)s)"
        return text


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage error is one line ``error: <prog>: <message>`` and exit code 2,
    and every ``--help`` shows the defaults."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", _DefaultsFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str):
        self.exit(2, f"error: {self.prog}: {message}\n")


def _version() -> str:
    from ._version import __version__
    from .sumo.connection import sumo_version

    return f"vc_traci {__version__} (libsumo {sumo_version()}, Python {sys.version.split()[0]})"


def _shell_words(text: str) -> list[str]:
    """``--sumo-args "..."``: split like a shell does."""
    import shlex

    try:
        return shlex.split(text)
    except ValueError as err:
        raise argparse.ArgumentTypeError(f"{err} in {text!r}") from None


def _scenario_path(text: str) -> str:
    """A scenario path as given, else one shipped with vc_traci (``metro_line`` or
    ``sumo_scenarios/metro_line`` from any directory)."""
    from .config import find_scenario

    return str(find_scenario(text))


def _number(kind, lo=None, hi=None, lo_open=False):
    """An argparse ``type=``: a finite int/float in [lo, hi] ((lo, hi] with ``lo_open``)."""

    def convert(text: str):
        try:
            value = kind(text)
        except (ValueError, OverflowError):
            what = "an integer" if kind is int else "a number"
            raise argparse.ArgumentTypeError(f"must be {what}, got {text!r}") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
        if lo is not None and (value <= lo if lo_open else value < lo):
            raise argparse.ArgumentTypeError(
                f"must be {'>' if lo_open else '>='} {lo:g}, got {text}"
            )
        if hi is not None and value > hi:
            raise argparse.ArgumentTypeError(f"must be <= {hi:g}, got {text}")
        return value

    convert.__name__ = kind.__name__  # argparse names the type in its messages
    return convert


def _check_out(path, default=None) -> None:
    from .atomic import check_out_dir

    check_out_dir(path if path is not None else default)


def _add_controller_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--backend",
        choices=("exact", "osqp"),
        default="exact",
        help="QP backend: exact closed form or OSQP",
    )
    p.add_argument(
        "--class-k",
        choices=("square", "signed_square", "linear"),
        default="square",
        help="class-K function alpha (square: the paper's)",
    )
    p.add_argument(
        "--class-k-gain",
        type=_number(float, 0.0, 1e6, lo_open=True),
        default=1.0,
        help="gain k of alpha",
    )


def _cmd_paper(args) -> int:
    from .control.barriers import ClassK
    from .control.controller import ControllerParams
    from .studies.paper import format_table, run_paper

    steps = PAPER_DURATION_S / args.dt
    if steps > MAX_STEPS:
        from .errors import ConfigError

        raise ConfigError(
            "--dt",
            f"{PAPER_DURATION_S:g} s / {args.dt:g} s = {steps:.3g} steps, more than "
            f"{MAX_STEPS:.0e}",
        )
    controller = ControllerParams(
        class_k=ClassK(args.class_k, args.class_k_gain), backend=args.backend
    )
    _check_out(args.out)
    summaries = run_paper(args.out, controller, dt_s=args.dt)
    print(format_table(summaries))
    print(
        f"outputs in {args.out}/<case>/ (trajectory.csv, summary.json, velocity/spacing/force.png)"
    )
    return 0


def _cmd_bench(args) -> int:
    from .studies.bench import SIZES, bench_json, format_bench, run_bench

    sizes = tuple(args.sizes) if args.sizes else SIZES
    if max(sizes) * args.steps > MAX_STEPS:
        from .errors import ConfigError

        raise ConfigError(
            "--steps",
            f"{max(sizes)} followers x {args.steps} steps = {max(sizes) * args.steps:.3g} "
            f"follower-steps, more than {MAX_STEPS:.0e}",
        )
    results = run_bench(sizes, steps=args.steps, repeats=args.repeats)
    print(format_bench(results))
    if args.json:
        print(bench_json(results))
    return 0


def _cmd_run(args) -> int:
    from .config import load_scenario
    from .sumo.runner import RunInterrupted, format_summary, run_scenario

    scenario = load_scenario(args.scenario)
    if args.out is None:
        from .sumo.runner import default_out_dir

        _check_out(default_out_dir(scenario, not args.no_vc))
    else:
        _check_out(args.out)
    from dataclasses import replace

    if args.end is not None:
        _check_end(args.end, scenario)
        scenario = replace(scenario, end_s=args.end)
    if args.deadlock_after is not None:
        scenario = replace(scenario, deadlock_after_s=args.deadlock_after)
    if args.output_format is not None:
        scenario = replace(scenario, output_format=args.output_format)
    extra = list(args.sumo_args or [])
    if args.seed is not None:
        extra += ["--seed", str(args.seed)]
    try:
        result = run_scenario(
            scenario,
            args.out,
            vc=not args.no_vc,
            gui=args.gui,
            progress=not args.no_progress,
            extra_sumo_args=extra,
            plots=not args.no_plots,
            quit_on_end=args.quit_on_end,
            command_line=["python", "-m", "vc_traci", *sys.argv[1:]],
        )
    except RunInterrupted as stopped:
        print(stopped.message, file=sys.stderr)
        return EXIT_INTERRUPTED
    print(format_summary(result.summary))
    print(f"outputs in {result.out_dir}")
    for figure in result.figures:
        print(f"figure: {figure}")
    if result.deadlock_message:
        print(result.deadlock_message, file=sys.stderr)
        return EXIT_DEADLOCK
    return 0


def _check_end(end_s: float, scenario) -> None:
    """``--end`` within the step limit of the scenario's step length."""
    if end_s / scenario.step_length_s > MAX_STEPS:
        from .errors import ConfigError

        raise ConfigError(
            "--end",
            f"{end_s:g} s / step_length_s {scenario.step_length_s:g} s = "
            f"{end_s / scenario.step_length_s:.3g} steps, more than {MAX_STEPS:.0e}",
        )


def _cmd_bench_run(args) -> int:
    from .config import load_scenario
    from .studies.bench_sumo import format_ratio, run_ratio_bench

    scenario = load_scenario(args.scenario)
    if args.end is not None:
        _check_end(args.end, scenario)
    result = run_ratio_bench(args.scenario, repeats=args.repeats, end_s=args.end)
    print(format_ratio(result))
    if args.json:
        import json

        print(json.dumps(result))
    return 0


def _cmd_bench_scale(args) -> int:
    from .studies.bench_scale import SIZES, format_scale, run_scale_bench, scale_json

    if args.keep is not None:
        from .atomic import check_out_dir

        check_out_dir(args.keep, "--keep")
    sizes = list(dict.fromkeys(args.sizes or SIZES))  # a size given twice is run once
    results = run_scale_bench(sizes, sim_s=args.sim_s, repeats=args.repeats, keep=args.keep)
    print(format_scale(results))
    if args.json:
        print(scale_json(results))
    return 0


def _cmd_compare(args) -> int:
    from .studies.compare import compare, ratio_table

    platforms = ("train", "convoy") if args.platforms == "both" else (args.platforms,)
    _check_out(args.out)
    table = compare(
        args.scenario,
        args.out,
        platforms=platforms,
        sizes=args.sizes,
        min_passes=args.passes,
        warmup_s=args.warmup,
        vc_signalling=(
            ("fixed_block", "moving_block") if args.vc_signalling == "both" else args.vc_signalling
        ),
        workers=args.workers,
        progress=not args.no_progress,
    )
    print(ratio_table(table))
    print(
        f"outputs in {args.out} (comparison.csv, stations_by_mode.csv, throughput_<platforms>.png, "
        "train_graph_<platforms>_<mode>.png"
        + (", capacity_curve.png/.csv)" if len(args.sizes or [0]) > 1 else ")")
    )
    return 0


def _sizes(text: str) -> list[int]:
    """Convoy sizes: ``3``, ``1,2,4`` or ``1-6``."""
    try:
        if "-" in text:
            lo, hi = (int(x) for x in text.split("-", 1))
            sizes = list(range(lo, hi + 1))
        else:
            sizes = [int(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected e.g. 3, 1,2,4 or 1-6, got {text!r}") from None
    if not sizes or any(not 1 <= s <= 20 for s in sizes):
        raise argparse.ArgumentTypeError(f"convoy sizes must be in 1..20, got {text!r}")
    return sizes


def _cmd_sweep(args) -> int:
    from .studies.sweep import check_points, load_spec, run_sweep

    # A bad spec or grid point (its scenario generated and loaded, cheap) is reported before
    # anything is written; run_sweep checks again (it is also called without the CLI).
    check_points(load_spec(args.spec))
    _check_out(args.out)
    r = run_sweep(
        args.spec,
        args.out,
        workers=args.workers,
        scheduler=args.scheduler,
        progress=not args.no_progress,
    )
    print(
        f"{r['runs']} runs: {r['ran']} ran, {r['skipped']} already done, "
        f"{len(r['failed'])} failed, {r['wall_s']:.1f} s wall; results in {args.out}/results.csv"
    )
    for f in r["failed"]:
        print(f"failed: {f}", file=sys.stderr)
    return 1 if r["failed"] else 0


def _cmd_safety(args) -> int:
    from .studies.safety import safety_table

    if not args.no_sumo:
        from .config import load_scenario

        load_scenario(args.scenario)
    _check_out(args.out)
    tables = safety_table(
        args.out, None if args.no_sumo else args.scenario, progress=not args.no_progress
    )
    for t in tables:
        if t is not None:
            print(t.to_string(index=False, float_format=lambda x: f"{x:.4f}"))
            print()
    names = "safety.csv, faults.csv" + ("" if args.no_sumo else ", sumo_faults.csv")
    print(f"written in {args.out}: {names}")
    return 0


def _cmd_init(args) -> int:
    from .scaffold import init_scenario

    result = init_scenario(args.folder, sumocfg=args.sumocfg, force=args.force)
    print(f"wrote {result.path}: {result.summary()}")
    return 0


def _cmd_config_reference(args) -> int:
    from .config_schema import reference_markdown

    sys.stdout.write(reference_markdown())
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="python -m vc_traci",
        description="Virtually coupled trains under a HOCBF controller, with Eclipse SUMO.",
        epilog="Start with: python -m vc_traci run sumo_scenarios/metro_line",
    )
    parser.add_argument("--version", action="version", version=_version())
    sub = parser.add_subparsers(dest="command", parser_class=OneLineParser, metavar="COMMAND")

    p = sub.add_parser("run", help="simulate a SUMO scenario folder with VC convoys")
    p.add_argument(
        "scenario",
        type=_scenario_path,
        help="scenario folder (a .sumocfg and vc.toml), its vc.toml or its .sumocfg",
    )
    p.add_argument("--out", help="output folder (default: a new timestamped folder under runs/)")
    p.add_argument(
        "--no-vc",
        action="store_true",
        help="baseline: every train, followers included, under SUMO's Rail model",
    )
    p.add_argument(
        "--end",
        type=_number(float, 0.0, 1e9, lo_open=True),
        help="simulate until this time [s] (default: vc.toml's end_s, else the sumocfg's end; "
        "without any, until no train is left or expected)",
    )
    p.add_argument(
        "--deadlock-after",
        type=_number(float, 0.0, 1e9, lo_open=True),
        metavar="S",
        help="stop (exit code 3) when no train has moved for this long [s] (default: "
        "vc.toml's deadlock_after_s, 600)",
    )
    p.add_argument("--seed", type=_number(int, 0, 2**31 - 1), help="SUMO's random seed")
    p.add_argument(
        "--sumo-args",
        type=_shell_words,
        metavar='"ARGS"',
        help='more SUMO options, e.g. "--fcd-output fcd.xml --no-warnings" (FCD: replay in '
        "sumo-gui)",
    )
    p.add_argument(
        "--format",
        dest="output_format",
        choices=OUTPUT_FORMATS,
        help="format of the tables (trajectory, stations, headways, passes, couplings): "
        "parquet (full precision) or csv (rounded to physical precision) (default: vc.toml's "
        "output_format, parquet)",
    )
    p.add_argument("--no-plots", action="store_true", help="write no figures")
    p.add_argument("--gui", action="store_true", help="run in sumo-gui (through traci)")
    p.add_argument(
        "--quit-on-end", action="store_true", help="with --gui: close the window at the end"
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("init", help="write a commented vc.toml for a SUMO scenario folder")
    p.add_argument("folder", help="the scenario folder (with its .sumocfg)")
    p.add_argument("--sumocfg", help="the .sumocfg to read (default: the folder's only one)")
    p.add_argument("--force", action="store_true", help="overwrite an existing vc.toml")
    p.set_defaults(func=_cmd_init)

    p = sub.add_parser("config-reference", help="print the vc.toml reference (markdown)")
    p.set_defaults(func=_cmd_config_reference)

    p = sub.add_parser("compare", help="capacity: fixed block vs moving block vs virtual coupling")
    p.add_argument("scenario", type=_scenario_path, help="scenario folder")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument(
        "--platforms",
        choices=("train", "convoy", "both"),
        default="both",
        help="platform rule shared by every mode: one train long (VC dwells train by train) "
        "or one convoy long (VC dwells convoy by convoy, moving block queues trains)",
    )
    p.add_argument(
        "--sizes",
        type=_sizes,
        default=None,
        help="VC convoy sizes, e.g. 3, 1,2,4 or 1-6 (more than one: the capacity curve; "
        "default: the scenario's)",
    )
    p.add_argument(
        "--passes",
        type=_number(int, 2, 100_000),
        default=30,
        help="passes every station must have after the warm-up (the demand grows until it has)",
    )
    p.add_argument(
        "--warmup",
        type=_number(float, 0.0, 1e6),
        default=None,
        help="warm-up [s] (default: detected, the first pass at the last station)",
    )
    p.add_argument(
        "--vc-signalling",
        choices=("fixed_block", "moving_block", "both"),
        default="both",
        help="block system between VC convoys; both (default): VC over each, each beside "
        "the block system it runs on",
    )
    p.add_argument("--workers", type=_number(int, 1, 256), default=2, help="runs in parallel")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_compare)

    p = sub.add_parser("sweep", help="capacity study over a parameter grid, resumable")
    p.add_argument("spec", help="sweep spec (TOML)")
    p.add_argument("--out", required=True, help="output folder (results.csv, figures)")
    p.add_argument("--workers", type=_number(int, 1, 1024), default=1, help="local parallel runs")
    p.add_argument("--scheduler", help="Dask scheduler address (pip install 'vc_traci[dask]')")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_sweep)

    p = sub.add_parser("safety-table", help="true RBD margin per formulation and step length")
    p.add_argument("--out", required=True, help="output folder (safety.csv, faults.csv)")
    p.add_argument(
        "--scenario", type=_scenario_path, default="metro_line_one_way", help="SUMO scenario rows"
    )
    p.add_argument("--no-sumo", action="store_true", help="only the standalone rows")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_safety)

    p = sub.add_parser("bench-run", help="wall time of a VC run vs --no-vc, alternating, as ratio")
    p.add_argument(
        "scenario",
        nargs="?",
        type=_scenario_path,
        default="metro_line_one_way",
        help="scenario folder, or a shipped scenario's name",
    )
    p.add_argument("--repeats", type=_number(int, 1, 1000), default=3, help="pairs of runs")
    p.add_argument(
        "--end",
        type=_number(float, 0.0, 1e9, lo_open=True),
        help="simulate only until this time [s]",
    )
    p.add_argument("--json", action="store_true", help="print a JSON line last")
    p.set_defaults(func=_cmd_bench_run)

    p = sub.add_parser(
        "bench-scale",
        help="wall per simulated second vs network size: bare SUMO, --no-vc, VC",
    )
    p.add_argument(
        "--sizes",
        type=_number(int, 1, 100_000),
        nargs="+",
        help="trains on the network at once, one generated scenario each (default: 12 100 300 "
        "1000 3000)",
    )
    p.add_argument(
        "--sim-s",
        type=_number(float, 0.0, 1e5, lo_open=True),
        default=60.0,
        help="simulated seconds timed per run, from t = 0 [s]",
    )
    p.add_argument(
        "--repeats", type=_number(int, 1, 1000), default=2, help="runs per variant; best of them"
    )
    p.add_argument("--keep", metavar="DIR", help="keep the generated scenarios in DIR")
    p.add_argument("--json", action="store_true", help="print a JSON line last")
    p.set_defaults(func=_cmd_bench_scale)

    p = sub.add_parser("paper", help="reproduce the paper's case study (nominal and delay)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument(
        "--dt",
        type=_number(float, 1e-4, 5.0),
        default=0.02,
        help="step length [s], 1e-4 to 5",
    )
    _add_controller_args(p)
    p.set_defaults(func=_cmd_paper)

    p = sub.add_parser("bench", help="controller cost per follower-step, exact vs osqp")
    p.add_argument("--json", action="store_true", help="print a JSON line last")
    p.add_argument(
        "--sizes",
        type=_number(int, 1, 1_000_000),
        nargs="+",
        help="follower counts (default: 2 100 1000 10000)",
    )
    p.add_argument(
        "--steps",
        type=_number(int, 1, MAX_STEPS),
        default=500,
        help="control steps per measurement",
    )
    p.add_argument(
        "--repeats", type=_number(int, 1, 1000), default=3, help="best of this many runs"
    )
    p.set_defaults(func=_cmd_bench)
    return parser


def _md(text: str) -> str:
    """Text for a markdown table cell."""
    return " ".join(text.split()).replace("|", "\\|")


def reference_markdown() -> str:
    """Every command with its options, their defaults and help, as markdown: the reference in
    docs/cli.md (``tools/update_docs.py`` writes it there; a test keeps it equal)."""
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    helps = {c.dest: c.help for c in sub._choices_actions}
    out = []
    for name, p in sub.choices.items():
        formatter = p._get_formatter()
        usage = " ".join(p.format_usage().split()).removeprefix("usage: ")
        out += [f"### `{name}`", "", f"{helps[name][0].upper()}{helps[name][1:]}.", ""]
        out += ["```", usage, "```", ""]
        rows = []
        for action in p._actions:
            if action.dest == "help":
                continue
            if action.option_strings:
                arg = ", ".join(action.option_strings)
                if action.nargs != 0:
                    metavar = formatter._get_default_metavar_for_optional(action)
                    arg += " " + formatter._format_args(action, metavar)
            else:
                arg = action.metavar or action.dest.upper()
            text = formatter._expand_help(action) if action.help else ""
            rows.append(f"| `{_md(arg)}` | {_md(text)} |")
        if rows:
            out += ["| argument | meaning |", "|---|---|", *rows, ""]
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:  # the command list, not an error
        parser.print_help()
        return 0
    try:
        return args.func(args)
    except VcTraciError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
