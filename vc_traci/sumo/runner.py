"""The ``run`` command: one SUMO simulation of a scenario, with or without virtual coupling.

Writes into the output folder: the tables ``trajectory``, ``stations``, ``headways``, ``passes``
and ``couplings`` (``<table>.parquet``, or ``<table>.csv`` with ``output_format = "csv"``), SUMO's
own outputs under ``sumo/`` and, last, ``summary.json`` (its presence marks a finished run).
During the run the tables are streamed to partial files (``<table>.partial/`` part files or
``<table>.partial.csv``, :mod:`vc_traci.sumo.streams`); a run stopped by SIGINT or SIGTERM keeps
them and writes ``PARTIAL.json`` instead of ``summary.json``.
"""

from __future__ import annotations

import signal
import threading
import time
import xml.etree.ElementTree as ET
from datetime import datetime
from pathlib import Path
from typing import NamedTuple

from analysis import metrics

from .. import atomic
from ..config import Scenario
from ..errors import ConfigError
from ..outputs import OUTPUT_FORMATS, rounded, table_file
from . import connection
from .coupling import TURNBACK_RELEASE
from .moves import TURNBACK_COLUMNS
from .plugin import COUPLING_COLUMNS, TELEPORT_OPTIONS, VirtualCouplingListener
from .recorder import RunRecorder
from .streams import PartialOutputs, remove_tables, write_table
from .turnback import LEAD_REASON, REFORM_REASON
from .watch import MotionWatch

GUI_DELAY_MS = 100  # sumo-gui's pause per step, so trains can be followed
GUI_ZOOM = 3000.0  # sumo-gui zoom [%] on the first convoy: about 400 m of line in view


def default_out_dir(scenario: Scenario, vc: bool) -> Path:
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    return Path("runs") / f"{scenario.folder.name}-{stamp}{'' if vc else '-novc'}"


# Options vc_traci gives SUMO itself, and where to change them instead.
MANAGED_OPTIONS = {
    "-c": "the scenario's sumocfg",
    "--configuration-file": "the scenario's sumocfg",
    "--step-length": "vc.toml's step_length_s",
    "--end": "--end or vc.toml's end_s",
    "--stop-output": "written to sumo/stops.xml",
    "--collision-output": "written to sumo/collisions.xml",
    "--message-log": "written to sumo/messages.log",
    "--error-log": "written to sumo/sumo.log",
}


def sumo_args(scenario: Scenario, sumo_dir: Path, extra: list[str] | None = None) -> list[str]:
    args = [
        "-c",
        str(scenario.sumocfg),
        "--step-length",
        repr(scenario.step_length_s),
        "--stop-output",
        str(sumo_dir / "stops.xml"),
        "--collision-output",
        str(sumo_dir / "collisions.xml"),
        "--no-step-log",
        "true",
        "--duration-log.disable",
        "true",
        # Warnings and errors in sumo.log, the other messages beside it: one file for both
        # loses SUMO's reason when it fails to start (the log stays empty).
        "--message-log",
        str(sumo_dir / "messages.log"),
        "--error-log",
        str(sumo_dir / "sumo.log"),
    ]
    if scenario.end_s is not None:
        args += ["--end", repr(scenario.end_s)]
    extra = list(extra or [])
    for given in extra:
        if given in MANAGED_OPTIONS:
            raise ConfigError(
                "--sumo-args",
                f"{given} is set by vc_traci ({MANAGED_OPTIONS[given]}); SUMO refuses an "
                "option given twice",
            )
    if "--collision.action" not in extra:
        # A collision is never hidden: SUMO's default (teleport) would move a colliding train
        # ahead and turn one collision into an absurd gap; warn keeps both where they are.
        args += ["--collision.action", "warn"]
    for option in TELEPORT_OPTIONS:
        if f"--{option}" not in extra:
            # VC followers must never be teleported (a follower waiting behind a long dwell
            # would be put ahead of its predecessor); the listener refuses to run otherwise.
            args += [f"--{option}", "-1"]
    return args + extra


def count_warnings(path: Path) -> tuple[int, int]:
    """(warnings, of which SUMO braked a train beyond its decel: "performs emergency braking",
    or stopped it at once: "performs emergency stop", e.g. a train commanded on where it must
    reverse) in SUMO's log."""
    if not path.is_file():
        return 0, 0
    warnings = emergency = 0
    with open(path, encoding="utf-8", errors="replace") as fh:
        for line in fh:
            if line.startswith("Warning:"):
                warnings += 1
                emergency += "performs emergency braking" in line or (
                    "performs emergency stop" in line
                )
    return warnings, emergency


def count_collisions(path: Path) -> int:
    if not path.is_file():
        return 0
    try:
        return sum(1 for _ in ET.parse(path).getroot().iter("collision"))
    except ET.ParseError:
        return 0


class RunResult:
    """A finished run: ``out_dir`` (its folder), ``summary`` (summary.json as a dict),
    ``figures`` (the paths of the figures drawn) and :meth:`table` (its tables as DataFrames)."""

    def __init__(self, out_dir: Path, summary: dict, recorder: RunRecorder, figures=()):
        self.out_dir, self.summary, self.recorder = out_dir, summary, recorder
        self.figures = list(figures)

    def table(self, name: str, columns: list[str] | None = None):
        """The run's table ``name`` (``trajectory``, ``stations``, ``headways``, ``passes`` or
        ``couplings``) as a pandas DataFrame (:func:`vc_traci.outputs.read_table`)."""
        from ..outputs import read_table

        return read_table(self.out_dir, name, columns)

    @property
    def deadlock_message(self) -> str | None:
        d = self.summary.get("deadlock")
        return d["message"] if d else None


class RunInterrupted(KeyboardInterrupt):
    """A run stopped by SIGINT or SIGTERM: its partial result is in ``out_dir``."""

    def __init__(self, out_dir: Path, sim_s: float, signal_name: str, output_format="parquet"):
        super().__init__(f"{signal_name} at t = {sim_s:.1f} s")
        self.out_dir, self.sim_s, self.signal_name = out_dir, sim_s, signal_name
        self.output_format = output_format

    @property
    def message(self) -> str:
        partial = "*.partial.csv" if self.output_format == "csv" else "*.partial/ (parquet parts)"
        return (
            f"interrupted ({self.signal_name}) at t = {self.sim_s:.1f} s: partial result in "
            f"{self.out_dir} (PARTIAL.json, {partial}; no summary.json)"
        )


class _StopRequests:
    """SIGINT and SIGTERM ask the run to stop after the step under way (installed in the main
    thread only, and not over a signal that is ignored); a second one interrupts at once."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self):
        self.signal: str | None = None
        self._saved = {}

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            for sig in self.SIGNALS:
                if signal.getsignal(sig) in (signal.SIG_IGN, None):
                    continue
                self._saved[sig] = signal.signal(sig, self._handle)
        return self

    def _handle(self, signum, frame):
        if self.signal is not None:
            raise KeyboardInterrupt
        self.signal = signal.Signals(signum).name

    def __exit__(self, *exc):
        for sig, handler in self._saved.items():
            signal.signal(sig, handler)
        self._saved = {}
        return False


def write_partial(out_dir: Path, reason: str, sim_s: float, stream: PartialOutputs, **extra):
    """``PARTIAL.json``: this folder holds a run that did not finish, and which files it has."""
    data = {"partial": True, "reason": reason, "sim_s": sim_s, "files": stream.files()}
    data["format"] = stream.output_format
    data["rows"] = {k: s.rows for k, s in stream.streams.items()}
    data.update(extra)
    atomic.write_json(out_dir / "PARTIAL.json", data)


def provenance(scenario: Scenario, command_line: list[str] | None) -> dict:
    """How a result folder was made: versions, command, scenario (absolute path, hash of its
    files), resolved parameters."""
    import hashlib
    import sys

    from .._version import __version__
    from ..config import read_sumocfg

    files = read_sumocfg(scenario.sumocfg, str(scenario.config_file))
    paths = [scenario.config_file, scenario.sumocfg] + [p for v in files.values() for p in v]
    digest = hashlib.sha256()
    for path in sorted({Path(p).resolve() for p in paths}):
        digest.update(path.name.encode() + b"\0" + path.read_bytes())
    return {
        "versions": {
            "vc_traci": __version__,
            "sumo": connection.sumo_version(),
            "python": sys.version.split()[0],
        },
        "command_line": list(command_line) if command_line else None,
        "scenario_path": str(scenario.folder.resolve()),
        "scenario_sha256": digest.hexdigest(),
        "scenario_files": [str(Path(p).resolve()) for p in paths],
        "controller": scenario.controller.as_mapping(),
        "train": scenario.train.as_dict(),
        "trains": {k: v.as_dict() for k, v in scenario.trains.items()},
        "step_length_s": scenario.step_length_s,
        "end_s": scenario.end_s,
        "deadlock_after_s": scenario.deadlock_after_s,
    }


def expected_end_s(scenario: Scenario, api) -> float | None:
    """When the run should end [s]: the configured end, or earlier when every train has
    finished its route (last depart + its route at line speed + its dwell times, x 1.2)."""
    configured = scenario.end_s if scenario.end_s is not None else api.simulation.getEndTime()
    configured = configured if configured and configured > 0 else None
    finish, running_of = 0.0, {}
    for info in scenario.vehicles.values():
        if info.depart is None:
            continue
        if info.route not in running_of:
            try:
                lanes = [f"{e}_0" for e in info.route]
                running_of[info.route] = sum(
                    api.lane.getLength(x) / max(api.lane.getMaxSpeed(x), 1.0) for x in lanes
                )
            except (api.TraCIException, ValueError):
                return configured
        finish = max(finish, info.depart + 1.2 * (running_of[info.route] + info.dwell_s))
    if configured is None:
        return finish or None
    return min(configured, finish) if finish else configured


def run_scenario(
    scenario: Scenario,
    out_dir: str | Path | None = None,
    vc: bool = True,
    gui: bool = False,
    progress: bool = True,
    extra_sumo_args=None,
    plots: bool = False,
    quit_on_end: bool = False,
    command_line: list[str] | None = None,
    round_csv: bool = True,
    warmup_s: float = 0.0,
    listener_options: dict | None = None,
    output_format: str | None = None,
) -> RunResult:
    """Simulate ``scenario``; ``vc=False`` leaves every train to SUMO (the baseline).

    ``plots`` draws the run's figures (:func:`analysis.run_plots.plot_run`); ``gui`` runs
    sumo-gui with the scenario's view settings, its window open at the end unless
    ``quit_on_end``. ``command_line`` is recorded in summary.json. The tables are written in
    ``output_format`` (``parquet`` or ``csv``; default: the scenario's ``output_format``).
    Parquet values are as computed (full precision); CSV values are rounded to their physical
    precision (:data:`vc_traci.outputs.DECIMALS`) unless ``round_csv`` is False.
    Station rates count passes after ``warmup_s`` (:func:`analysis.metrics.station_summary`).
    ``listener_options`` go to :class:`VirtualCouplingListener` (e.g. ``io="subscriptions"``,
    ``compiled=False``: the numpy reference; results are the same, only the cost differs).
    """
    fmt = output_format or scenario.output_format
    if fmt not in OUTPUT_FORMATS:
        raise ConfigError("output_format", f"must be one of {OUTPUT_FORMATS}, got {fmt!r}")
    if gui:
        connection.check_display()
    out_dir = Path(out_dir) if out_dir else default_out_dir(scenario, vc)
    sumo_dir = out_dir / "sumo"
    sumo_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "summary.json").unlink(missing_ok=True)  # a stale one would look finished
    args = sumo_args(scenario, sumo_dir, extra_sumo_args)
    if gui:
        args += ["--start"] + (["--quit-on-end"] if quit_on_end else [])
        view = scenario.folder / "gui-settings.xml"
        if view.is_file() and "--gui-settings-file" not in (extra_sumo_args or []):
            args += ["--gui-settings-file", str(view)]
        if "--delay" not in (extra_sumo_args or []):
            args += ["--delay", str(GUI_DELAY_MS)]  # about real time at 0.1 s steps
    (out_dir / "PARTIAL.json").unlink(missing_ok=True)
    remove_tables(out_dir)  # an earlier run's tables (either format) are not this run's
    import shutil

    shutil.copyfile(scenario.config_file, out_dir / "vc.toml")  # how it was configured
    tidy = rounded if round_csv and fmt == "csv" else (lambda frame: frame)
    convoy_of = scenario.convoy_of
    with _StopRequests() as stop:
        sim = _simulate(
            scenario, out_dir, args, vc, gui, progress, stop, tidy, convoy_of, fmt, listener_options
        )
        if sim.ended == "interrupted":
            sim.stream.close()
            write_partial(
                out_dir,
                "interrupted",
                sim.sim_s,
                sim.stream,
                signal=stop.signal,
                scenario=str(scenario.folder),
                command_line=command_line,
            )
            raise RunInterrupted(out_dir, sim.sim_s, stop.signal, fmt)
        return _finish(scenario, out_dir, vc, plots, command_line, warmup_s, tidy, sim)


class _Simulated(NamedTuple):
    """What the simulation loop leaves for the outputs."""

    listener: VirtualCouplingListener
    recorder: RunRecorder
    stream: PartialOutputs
    watch: MotionWatch
    ended: str
    sim_s: float
    wall_s: float
    signalling: str  # the block system SUMO runs: fixed_block or moving_block


def _simulate(scenario, out_dir, args, vc, gui, progress, stop, tidy, convoy_of, fmt, options=None):
    """The simulation loop, until no vehicle is expected, the end time, a deadlock or a stop
    request; its outputs streamed to the partial files."""
    stream = ended = None
    with connection.console_silenced(not gui) as console:
        api = connection.start(args, gui)
        signalling = connection.signalling(api, args)
        # Compiled kernels are loaded (or, on a fresh install, compiled) before the clock
        # starts: the run's wall time is the simulation's.
        from ..control import kernel
        from . import kernels

        kernel.warm_up()
        kernels.warm_up()
        wall0 = time.perf_counter()
        listener_id = None
        sim_s = 0.0
        try:
            options = dict(options or {})
            # This loop runs no user code: only rerouters (and the devices the listener looks
            # for) can change routes.
            options.setdefault("routes_can_change", api.rerouter.getIDCount() > 0)
            options.setdefault("others_may_stop", False)
            listener = VirtualCouplingListener(
                api, scenario, control=vc, colour_convoys=gui, **options
            )
            listener_id = api.addStepListener(listener)
            stream = PartialOutputs(out_dir, convoy_of, tidy, fmt)
            recorder = RunRecorder(listener, scenario.trajectory_every_s, stream)
            watch = MotionWatch(listener, scenario, scenario.deadlock_after_s)
            end = scenario.end_s if scenario.end_s is not None else api.simulation.getEndTime()
            bar = _progress(expected_end_s(scenario, api), progress, console) if progress else None
            last = 0.0
            follow = scenario.convoys[0][0] if gui and scenario.convoys else None
            loop0 = time.perf_counter()
            while ended is None:
                if stop.signal is not None:
                    ended = "interrupted"
                elif api.simulation.getMinExpectedNumber() <= 0:
                    ended = "no_vehicles"
                elif end and end > 0 and api.simulation.getTime() >= end - 1e-9:
                    ended = "end_time"
                if ended is not None:
                    break
                api.simulationStep()
                if follow is not None and follow in listener.row_of:
                    # The view follows the first convoy's leader, zoomed in on its convoy.
                    api.gui.trackVehicle("View #0", follow)
                    api.gui.setZoom("View #0", GUI_ZOOM)
                    follow = None
                recorder.update()
                if watch.update():
                    ended = "deadlock"
                now = listener.time_s
                if bar is not None and now - last >= 10.0:
                    last = _advance(bar, now, last)
            sim_s = api.simulation.getTime()
            listener.loop_wall_s = time.perf_counter() - loop0
            if bar is not None:
                bar.total = max(round(sim_s, 1), 1e-9)  # the run's real end
                bar.update(max(sim_s - last, 0.0))
                bar.close()
            recorder.finish()
        except BaseException as err:
            if stream is not None:
                stream.close()  # what was flushed stays readable
                interrupted = isinstance(err, KeyboardInterrupt)
                extra = {"signal": stop.signal or "SIGINT"} if interrupted else {"error": str(err)}
                t = listener.time_s
                write_partial(
                    out_dir, "interrupted" if interrupted else "error", t, stream, **extra
                )
                if interrupted:
                    raise RunInterrupted(out_dir, t, extra["signal"], fmt) from None
            if isinstance(err, connection.sumo_errors(api)):
                raise connection.failure(api, args, err, "SUMO stopped") from None
            raise
        finally:
            # libsumo keeps step listeners across simulations of one process: remove ours.
            if listener_id is not None:
                api.removeStepListener(listener_id)
            try:
                api.close()
            except connection.sumo_errors(api):
                pass
    wall_s = time.perf_counter() - wall0
    return _Simulated(listener, recorder, stream, watch, ended, sim_s, wall_s, signalling)


def _finish(
    scenario, out_dir, vc, plots, command_line, warmup_s, tidy, sim: _Simulated
) -> RunResult:
    """The final outputs of a run that ended (no vehicles left, end time or deadlock)."""
    listener, recorder, stream, watch, ended, sim_s, wall_s, signalling = sim
    sumo_dir = out_dir / "sumo"
    warnings, emergency_warnings = count_warnings(sumo_dir / "sumo.log")
    convoy_of = scenario.convoy_of
    stops = metrics.station_table(recorder.stop_events(), convoy_of)
    passes = recorder.pass_events()
    import pandas as pd

    couplings = pd.DataFrame(listener.coupling_events, columns=COUPLING_COLUMNS)
    if scenario.coupling.mode == "dynamic" and len(couplings):
        passes = passes.assign(convoy=metrics.convoy_labels(passes, couplings))
    headways = metrics.headway_table(passes, convoy_of)
    positions = listener.geometry.station_positions()
    # Stations by position; ties (branch stations at one chainage) in the order of their first
    # pass, not a set's (string hashing varies per process: the order did).
    order = sorted(
        dict.fromkeys(passes["station"]), key=lambda sid: positions.get(sid, float("inf"))
    )
    stations = metrics.station_summary(passes, convoy_of, order, warmup_s=warmup_s)
    # Turnbacks: each reversal a pass of the edge it was made on, rated as a station is.
    reversals = pd.DataFrame(listener.moves.reversal_events, columns=TURNBACK_COLUMNS)
    turnbacks = metrics.turnback_summary(reversals, convoy_of, warmup_s=warmup_s)
    for st in stations:
        st["position_m"] = positions.get(st["station"])
    summary = {
        # compare's names: the mode, and the block system between trains (VC: between convoys).
        "mode": "virtual_coupling" if vc else signalling,
        "signalling": signalling,
        "scenario": str(scenario.folder),
        "stations": stations,
        "warmup_s": warmup_s,
        "line_capacity": metrics.line_capacity(stations, turnbacks),
        # Trains that were followers at some time (dynamic coupling: those that coupled).
        "followers": len(
            set(scenario.predecessor)
            | set(couplings.loc[couplings["event"] == "coupling", "follower"])
        )
        if vc
        else 0,
        "couplings": int((couplings["event"] == "coupling").sum()),
        "decouplings": int((couplings["event"] == "decoupling").sum()),
        "turnbacks": {
            **_turnbacks(couplings, listener.moves.reversal_events),
            # Reversals of the static convoys' followers: each should come after a release
            # (releases below this: a follower turned back uncoupled, e.g. never formed again).
            "follower_reversals": int(reversals["train"].isin(scenario.predecessor).sum())
            if vc and scenario.coupling.mode != "dynamic"
            else None,
            # "train": followers formed again that closed up at a station, and the time
            # their leaders held there for them beyond their own dwells.
            "closed_up": listener.holds.closed_up if vc else None,
            "leader_hold_s": round(listener.holds.hold_s, 1) if vc else None,
            "places": turnbacks,
        },
        "convoys": {
            name: list(c) for name, c in zip(scenario.convoy_names, scenario.convoys, strict=True)
        },
        "min_rbd_margin_m": recorder.min_margin
        if vc and recorder.min_margin < float("inf")
        else None,
        "energy": recorder.energy.summary(scenario.regen_efficiency),
        # The timetable's own rate (the route files' departures), beside the measured ones.
        "planned_trains_per_h": metrics.planned_rate_per_h(
            [v.depart for v in scenario.vehicles.values()]
        ),
        "collisions": count_collisions(sumo_dir / "collisions.xml"),
        "true_gap_overlaps": recorder.overlaps if vc else None,
        "max_follower_overspeed_mps": recorder.max_overspeed
        if vc and recorder.max_overspeed > -float("inf")
        else None,
        "infeasible_steps": listener.infeasible_steps,
        # Follower-steps that went on into an unsignalled junction before a foe with right of
        # way, too close to stop at SB (docs/coupling.md).
        "junction_commits": listener.authority.junction_commits if vc else None,
        # Commands on followers that the listener did not send (a user's loop), overridden;
        # vehicles removed or moved by someone else (a move that would close a convoy's gap
        # is undone). All 0 in a run of ``run``.
        "foreign_commands_overridden": listener.foreign_commands,
        "vehicles_removed_by_others": listener.fleet.removed_by_others,
        "moves_undone": listener.moves.undone,
        "moves_kept": listener.moves.kept,
        "max_follower_decel_mps2": listener.ride.max_decel_mps2 if vc else None,
        "follower_eb_steps": listener.ride.eb_steps if vc else None,
        "max_follower_jerk_mps3": listener.ride.max_jerk_mps3 if vc else None,
        "sumo_warnings": warnings,
        "sumo_emergency_braking_warnings": emergency_warnings,
        "wall_s": wall_s,
        "sim_s": sim_s,
        "ended": ended,  # "no_vehicles", "end_time" or "deadlock"
        "deadlock": None
        if ended != "deadlock"
        else {"message": watch.message, "after_s": scenario.deadlock_after_s, **watch.details},
        "realtime_factor": sim_s / wall_s if wall_s > 0 else None,
        "perf": {
            "follower_steps": listener.follower_steps,
            # Steps whose control ran fused (``vc_traci.sumo.fused``), and those it handed
            # to the general path half-way (by reason).
            "fused_steps": listener.fused.steps,
            "fused_handed_back": dict(listener.fused.handed_back),
            "membership_events": listener.membership_events,
            "membership_wall_s": listener.membership_wall_s,
            "membership_vehicles": listener.membership_vehicles,
            # The stepping loop alone [s] (wall_s also counts setting up and the outputs).
            "loop_wall_s": getattr(listener, "loop_wall_s", None),
            # Routes read every step (rerouters on the network), or only the watched ones'
            # and everyone's every ROUTE_CHECK_STEPS; a change that check found (expected: 0).
            "routes_can_change": listener.routes_can_change,
            "unexpected_route_changes": listener.unexpected_route_changes,
        },
        "step_length_s": scenario.step_length_s,
        "station_policy": scenario.station_policy,
        "provenance": provenance(scenario, command_line),
    }
    # The streamed trajectory is the final one (same rows, columns and values): a CSV renamed,
    # parquet parts merged into one file.
    fmt = stream.output_format
    stream.finalize_trajectory(out_dir / table_file("trajectory", fmt))
    if turnbacks:
        _pocket_occupancy(out_dir, turnbacks, listener.geometry, scenario)
    write_table(out_dir / table_file("stations", fmt), tidy(stops))
    write_table(out_dir / table_file("headways", fmt), tidy(headways))
    write_table(out_dir / table_file("passes", fmt), tidy(passes))
    write_table(out_dir / table_file("couplings", fmt), couplings)
    write_table(out_dir / table_file("turnbacks", fmt), tidy(reversals))
    stream.remove()
    figures = []
    if plots:
        from analysis import run_plots

        figures = run_plots.plot_run(out_dir, summary)
    atomic.write_json(out_dir / "summary.json", summary)
    return RunResult(out_dir, summary, recorder, figures)


def _advance(bar, now_s: float, last_s: float) -> float:
    """Move the progress bar to ``now_s``; a run that goes on past the expected end raises the
    total first (tqdm would drop it, and the total's format with it). Returns ``now_s``."""
    if bar.total and now_s > bar.total:
        bar.total = float(round(now_s + 10.0))
    bar.update(now_s - last_s)
    return now_s


def _progress(total, enabled: bool, stream=None):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(
        total=None if total is None else float(round(total)),
        file=stream,
        unit="sim s",
        desc="simulating",
        dynamic_ncols=True,
        bar_format="{l_bar}{bar}| {n:.0f}/{total:.0f} sim s [{elapsed}<{remaining}]"
        if total
        else "{desc}: {n:.0f} sim s [{elapsed}]",
    )


def format_summary(summary: dict) -> str:
    """The run's console report: the station table, the bottleneck and one line of safety and
    cost figures. A value that does not exist (no rate from one pass, no headway within a
    convoy of one) reads "none"."""
    lines = [
        f"{'station':8} {'trains/h':>9} {'convoys/h':>10} {'passes':>7} {'window s':>9} "
        f"{'hw within s':>12} {'hw between s':>13} {'hw convoy s':>12}"
    ]

    def f(x, w, p=1):
        return f"{x:{w}.{p}f}" if x is not None else f"{'none':>{w}}"

    for s in summary["stations"]:
        flag = "" if s["reliable"] else "  (few passes)"
        lines.append(
            f"{s['station']:8} {f(s['trains_per_h'], 9)} {f(s['convoys_per_h'], 10)} "
            f"{s['passes']:7d} {f(s['window_s'], 9, 0)} "
            f"{f(s['mean_within_convoy_headway_s'], 12)} "
            f"{f(s['mean_between_convoy_headway_s'], 13)} {f(s['mean_convoy_headway_s'], 12)}"
            f"{flag}"
        )
    for tb in (summary.get("turnbacks") or {}).get("places", []):
        lines.append(
            f"turnback {tb['turnback']}: {f(tb['trains_per_h'], 0)} trains/h through it "
            f"({tb['passes']} reversals in {f(tb['window_s'], 0, 0)} s), mean headway "
            f"{f(tb['mean_headway_s'], 0)} s"
        )
    tb = summary.get("turnbacks") or {}
    if tb.get("reversals"):
        lines.append(
            f"turnbacks: {tb['reversals']} reversals; convoys turned back as one "
            f"{tb.get('convoy_turnbacks', 0)} (couplings in reversed order "
            f"{tb.get('reversed_couplings', 0)}); followers released before a reversal "
            f"{tb['releases']}, coupled again {tb['recoupled']}"
        )
    cap = summary["line_capacity"]
    if cap["trains_per_h"] is None:
        lines.append("bottleneck: none (no station has a rate from enough passes)")
    else:
        rates = (
            f"{cap['trains_per_h']:.1f} trains/h, {cap['convoys_per_h']:.1f} convoys/h "
            f"({cap['passes']} passes in {cap['window_s']:.0f} s after a "
            f"{summary['warmup_s']:.0f} s warm-up; rates count whole convoy cycles)"
        )
        tied = cap.get("tied") or []
        if cap["bottleneck"] is not None:
            kind = cap.get("bottleneck_kind") or "station"
            ties = f"; {len(tied)} places tie: {', '.join(tied)}" if len(tied) > 1 else ""
            lines.append(f"bottleneck {cap['bottleneck']} ({kind}{ties}): {rates}")
        else:
            lines.append(
                f"bottleneck: none on the line (all {len(tied)} places tie: it runs at the "
                f"rate its trains are put on it): {rates}"
            )
    mode, signalling = summary["mode"], summary.get("signalling")
    if mode == "virtual_coupling":
        m = summary["min_rbd_margin_m"]
        m = "none" if m is None else f"{round(m, 3) + 0.0:.3f} m"  # no "-0.000 m" for -2e-13
        safety = (
            f"mode virtual_coupling over {signalling}: followers {summary['followers']}, "
            f"min RBD margin {m}, collisions {summary['collisions']} (follower overlaps "
            f"{summary['true_gap_overlaps']}), infeasible steps {summary['infeasible_steps']}, "
            f"follower steps braking beyond SB {summary['follower_eb_steps']}"
        )
    else:
        safety = (
            f"mode {mode}: SUMO drives every train (no followers), "
            f"collisions {summary['collisions']}"
        )
    lines.append(
        f"{safety}, SUMO emergency-braking warnings {summary['sumo_emergency_braking_warnings']}"
        f", {summary['sim_s']:.0f} sim s in {summary['wall_s']:.1f} s wall"
        + (f" ({rt:.0f}x real time)" if (rt := summary["realtime_factor"]) is not None else "")
    )
    return "\n".join(lines)


def _turnbacks(couplings, reversals: list) -> dict:
    """Reversals SUMO made (pockets, platform turnbacks); followers released before their
    predecessor's reversal, and how many of them coupled again later (behind any train);
    convoys that turned back as one and their couplings in reversed order."""
    released = couplings[
        (couplings["event"] == "decoupling") & (couplings["reason"] == TURNBACK_RELEASE)
    ]
    later = couplings[couplings["event"] == "coupling"]
    recoupled = sum(
        bool(((later["follower"] == f) & (later["time"] > t)).any())
        for f, t in zip(released["follower"], released["time"], strict=True)
    )
    return {
        "reversals": len(reversals),
        "releases": len(released),
        "recoupled": recoupled,
        # coupling.turnback = "convoy": convoys that turned back as one (one train leads
        # each out), and the couplings that formed them again in reversed order.
        "convoy_turnbacks": int(
            ((couplings["event"] == "decoupling") & (couplings["reason"] == LEAD_REASON)).sum()
        ),
        "reversed_couplings": int(
            ((couplings["event"] == "coupling") & (couplings["reason"] == REFORM_REASON)).sum()
        ),
    }


def _pocket_occupancy(out_dir: Path, places: list[dict], geometry, scenario) -> None:
    """Each turnback's ``occupancy``: the share of its rate window in which some part of a
    train is on the reversing edge or its twin, and ``mean_occupied_s``, how long a train is
    there a visit. From the trajectory's samples (every ``trajectory_every_s``): a train is
    on the pocket while its front is, and after, while its front is less than its length
    onto the edge it leaves the pocket by."""
    from ..outputs import read_table

    every_s = scenario.trajectory_every_s
    traj = read_table(out_dir, "trajectory", ["time", "train", "edge", "lane_pos"], partial=False)
    traj = traj.sort_values(["train", "time"], kind="stable")
    lengths = {
        v: scenario.trains.get(info.vtype, scenario.train).length_m
        for v, info in scenario.vehicles.items()
    }
    length = traj["train"].map(lengths).fillna(scenario.train.length_m)
    for tb in places:
        twin = geometry.bidi(tb["turnback"])
        front = traj["edge"].isin({tb["turnback"], twin} - {""})
        # The edge a train's front runs onto out of the pocket: the next sample's after twin.
        leaving = (traj["edge"].shift() == twin) & (traj["train"].shift() == traj["train"])
        out_edges = set(traj.loc[leaving, "edge"]) - {twin, tb["turnback"]}
        on = front | (traj["edge"].isin(out_edges) & (traj["lane_pos"] < length))
        start, window_s = tb.get("window_start_s"), tb.get("window_s")
        if start is None or not window_s:
            tb["occupancy"] = tb["mean_occupied_s"] = None
            continue
        inside = (traj["time"] >= start) & (traj["time"] <= start + window_s)
        times = traj.loc[inside, "time"].nunique()
        tb["occupancy"] = traj.loc[inside & on, "time"].nunique() / times if times else None
        samples = traj[on]
        visits = int(
            (
                (samples["train"] != samples["train"].shift())
                | (samples["time"].diff() > 1.5 * every_s)
            ).sum()
        )
        tb["mean_occupied_s"] = len(samples) * every_s / visits if visits else None
