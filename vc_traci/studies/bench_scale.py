"""Benchmark: wall time per simulated second against network size, on scaled metro_line_one_way
copies.

For every size (trains on the network at once) :func:`run_scale_bench` generates a scenario
once (:func:`vc_traci.studies.scaled.build_scaled_scenario`, steady state from t = 0) and times
three variants over the same ``sim_s`` simulated seconds from t = 0, each in its own child
process (libsumo runs one simulation per process):

- ``bare``: SUMO alone, ``connection.start(sumo_args(...))`` and a plain ``simulationStep()``
  loop, timed from after the start to after the loop; it also counts the trains on the network
  (``vehicle.getIDCount()`` after every step);
- ``no_vc``: ``run_scenario(..., vc=False)``, every train driven by SUMO, with vc_traci's
  listener and recorder (the stepping loop's wall, ``summary.json``'s ``perf.loop_wall_s``);
- ``vc``: ``run_scenario(..., vc=True)``, the followers under the controller;
- ``floor``: SUMO alone again, but with every command of a VC run replayed at its step and
  nothing read (:mod:`vc_traci.sumo.replay`). The commands are recorded once per size, in an
  untimed VC run. This is SUMO's own cost of commanded trains plus the commands: no
  controller that drives SUMO's trains by ``setSpeed`` can run faster. ``floor_exact`` says
  whether the replay ended where the VC run did (same odometer sum);
- ``floor_reads``: the floor plus reading the speed and odometer of every train after each
  step, the least a controller of all the trains must read.

The order of the three rotates from one (size, repeat) to the next, so a slow phase of a noisy
machine does not always hit the same variant. Every time is the best (minimum) over the
repeats, like ``bench``; the ratios are ratios of the bests. ``us_per_follower_step`` is the
controller's added cost, (vc wall - no_vc wall) / follower-steps. Membership cost is the
listener's ``perf`` counters (wall of the steps in which trains entered or left, per such
step), over all steps and without the first step, in which every train of the t = 0 state
enters at once.

Every run also reports its CPU share, the process's CPU time over its wall time while it
simulated (:func:`time.process_time`; SUMO runs in the process): well below 1, something else
had the cores and the run's times are too long. The table shows the lowest share of a size.
"""

from __future__ import annotations

import contextlib
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

from ..atomic import atomic_path
from .isolation import exit_with_parent, run_json_child

SIZES = (12, 100, 300, 1000, 3000)
VARIANTS = ("bare", "floor", "floor_reads", "no_vc", "vc")
SIM_S = 60.0
REPEATS = 2
SUMO_EXTRA = ["--no-warnings", "true"]


def run_scale_bench(
    sizes=SIZES,
    sim_s: float = SIM_S,
    repeats: int = REPEATS,
    keep: str | Path | None = None,
    log=sys.stderr,
) -> dict:
    """Time every variant at every size; returns ``{size: result}`` (see :func:`_result`).
    ``keep`` keeps the generated scenarios there (``<keep>/trains_<size>``); ``log`` gets
    one progress line per generation and per child run (None: silent)."""
    from .scaled import build_scaled_scenario

    results = {}
    with tempfile.TemporaryDirectory(prefix="vc_traci-scale-") as tmp:
        root = Path(keep) if keep is not None else Path(tmp)
        for i, size in enumerate(sizes):
            t0 = time.perf_counter()
            info = build_scaled_scenario(root / f"trains_{size}", size, end_s=sim_s)
            _say(
                log,
                f"{size} trains: {info.copies} copies of the line, a convoy every "
                f"{info.headway_s:.1f} s per copy, {info.vehicles} vehicles, generated in "
                f"{time.perf_counter() - t0:.1f} s",
            )
            commands = Path(tmp) / f"commands_{size}.pickle"
            recorded = _one("record", info.folder, sim_s, commands)
            _say(log, f"{size} trains: {recorded['commands']} commands of a VC run recorded")
            runs = {v: [] for v in VARIANTS}
            for r in range(repeats):
                k = (i + r) % len(VARIANTS)
                for variant in VARIANTS[k:] + VARIANTS[:k]:
                    run = _one(variant, info.folder, sim_s, commands)
                    if variant.startswith("floor"):
                        run["exact"] = run["odometer_sum_m"] == recorded["odometer_sum_m"]
                    runs[variant].append(run)
                    _say(
                        log,
                        f"{size} trains, repeat {r + 1}/{repeats}, {variant}: "
                        f"{1e3 * run['wall_s'] / run['sim_s']:.1f} ms/sim s"
                        + (f", CPU share {run['cpu_share']:.2f}" if run.get("cpu_share") else ""),
                    )
            results[size] = _result(runs)
    return results


def _result(runs: dict) -> dict:
    """One size's figures from its runs (lists per variant); times in ms of wall per
    simulated second, best of the repeats."""

    def best(v):
        return min(1e3 * r["wall_s"] / r["sim_s"] for r in runs[v])

    bare, no_vc, vc = best("bare"), best("no_vc"), best("vc")
    floor, floor_reads = best("floor"), best("floor_reads")
    sim_s = runs["vc"][0]["sim_s"]
    steps = runs["vc"][0]["perf"]["follower_steps"]
    added_s = (vc - no_vc) * sim_s / 1e3  # controller's added wall over the run
    events = sum(r["perf"]["membership_events"] for r in runs["vc"])
    wall = sum(r["perf"]["membership_wall_s"] for r in runs["vc"])
    later = [r["after_first_step"] for r in runs["vc"] if r.get("after_first_step")]
    later_events = sum(x["membership_events"] for x in later)
    later_wall = sum(x["membership_wall_s"] for x in later)
    later_vehicles = sum(x.get("membership_vehicles") or 0 for x in later)
    return {
        "bare": bare,
        "no_vc": no_vc,
        "vc": vc,
        "us_per_follower_step": 1e6 * added_s / steps if steps else None,
        "floor": floor,
        "vc_over_bare": vc / bare,
        "floor_over_bare": floor / bare,
        "vc_over_floor": vc / floor,
        "floor_reads": floor_reads,
        "floor_reads_over_bare": floor_reads / bare,
        "vc_over_floor_reads": vc / floor_reads,
        "floor_exact": all(r["exact"] for v in ("floor", "floor_reads") for r in runs[v]),
        "no_vc_over_bare": no_vc / bare,
        "vc_over_no_vc": vc / no_vc,
        "vc_realtime_factor": 1e3 / vc,
        "mean_trains": statistics.mean(r["mean_trains"] for r in runs["bare"]),
        "follower_steps": steps,
        "membership_events_per_sim_s": runs["vc"][0]["perf"]["membership_events"] / sim_s,
        "membership_ms_per_event": 1e3 * wall / events if events else None,
        "membership_ms_per_event_after_first_step": 1e3 * later_wall / later_events
        if later_events
        else None,
        # Per vehicle that came or went: a larger network changes more vehicles in a step.
        "membership_vehicles_per_event_after_first_step": later_vehicles / later_events
        if later_events and later_vehicles
        else None,
        "membership_ms_per_vehicle_after_first_step": 1e3 * later_wall / later_vehicles
        if later_vehicles
        else None,
        "collisions": max(r["collisions"] for v in ("no_vc", "vc") for r in runs[v]),
        "min_cpu_share": min(
            (r["cpu_share"] for v in VARIANTS for r in runs[v] if r.get("cpu_share")),
            default=None,
        ),
        "sim_s": sim_s,
        "repeats": len(runs["vc"]),
    }


def _one(variant: str, scenario: Path, sim_s: float, commands: Path) -> dict:
    with tempfile.TemporaryDirectory(prefix="vc_traci-scale-run-") as out:
        args = [variant, str(scenario), out, repr(float(sim_s)), str(commands)]
        return run_json_child("vc_traci.studies.bench_scale", args, f"bench-scale {variant} run")


def _say(log, text: str) -> None:
    if log is not None:
        print(f"bench-scale: {text}", file=log, flush=True)


# --- the child ------------------------------------------------------------------------------
def _child(variant: str, scenario: str, out: str, sim_s: str, commands: str) -> dict:
    """One timed run (in the child interpreter): ``wall_s``, ``sim_s`` and, per variant, the
    train count (bare), the replay's end (floor) or ``perf`` and collisions (no_vc, vc); or
    the untimed recording of a VC run's commands into the file ``commands`` (record)."""
    import dataclasses

    from ..config import load_scenario

    exit_with_parent()
    s = dataclasses.replace(load_scenario(scenario), end_s=float(sim_s))
    if variant == "bare":
        return _bare(s, Path(out))
    if variant.startswith("floor"):
        return _floor(s, Path(out), Path(commands), read_states=variant == "floor_reads")
    from ..sumo import runner

    if variant == "record":
        return _record(s, out, Path(commands))

    probe = _FirstStepProbe.install(runner)
    r = runner.run_scenario(s, out, vc=variant == "vc", progress=False, extra_sumo_args=SUMO_EXTRA)
    summary = r.summary
    return {
        # The stepping loop, as the bare run's (setting up and writing the outputs excluded).
        "wall_s": summary["perf"]["loop_wall_s"],
        "sim_s": summary["sim_s"],
        "perf": summary["perf"],
        "after_first_step": probe.after_first_step(summary["perf"]),
        "cpu_share": probe.cpu_share(),
        "collisions": summary["collisions"],
    }


@contextlib.contextmanager
def _sumo(scenario, out: Path):
    """SUMO started on the scenario with vc_traci's SUMO options (outputs in ``out/sumo``,
    teleports off), its console silenced; closed on exit."""
    from ..sumo import connection, runner

    sumo_dir = out / "sumo"
    sumo_dir.mkdir(parents=True, exist_ok=True)
    with connection.console_silenced():
        api = connection.start(runner.sumo_args(scenario, sumo_dir, SUMO_EXTRA))
        try:
            yield api
        finally:
            api.close()


def _bare(scenario, out: Path) -> dict:
    """SUMO's own loop over the scenario, with vc_traci's SUMO options (outputs, teleports)."""
    end = scenario.end_s
    with _sumo(scenario, out) as api:
        count = 0
        steps = 0
        wall0, cpu0 = time.perf_counter(), time.process_time()
        while api.simulation.getTime() < end - 1e-9:
            api.simulationStep()
            count += api.vehicle.getIDCount()
            steps += 1
        wall_s = time.perf_counter() - wall0
        cpu_s = time.process_time() - cpu0
        sim_s = api.simulation.getTime()
    return {
        "wall_s": wall_s,
        "sim_s": sim_s,
        "mean_trains": count / max(steps, 1),
        "cpu_share": cpu_s / wall_s if wall_s > 0 else None,
    }


def _record(scenario, out: str, commands: Path) -> dict:
    """A VC run with every command it sends to SUMO recorded (pickled to ``commands``)."""
    import pickle

    from ..sumo import connection, replay, runner

    api = connection.api_module()
    log = replay.CommandLog(scenario.step_length_s)
    with replay.recording(api, log):
        runner.run_scenario(scenario, out, vc=True, progress=False, extra_sumo_args=SUMO_EXTRA)
    with atomic_path(commands) as tmp:
        tmp.write_bytes(pickle.dumps(log))
    return {"commands": len(log), "odometer_sum_m": log.odometer_sum_m}


def _floor(scenario, out: Path, commands: Path, read_states: bool) -> dict:
    """SUMO's loop with the recorded commands replayed, nothing read (or only every train's
    speed and odometer)."""
    import pickle

    from ..sumo import replay

    log = pickle.loads(commands.read_bytes())
    with _sumo(scenario, out) as api:
        r = replay.replay(api, log, scenario.end_s, read_states)
    r["cpu_share"] = r.pop("cpu_s") / r["wall_s"] if r["wall_s"] > 0 else None
    return r


class _FirstStepProbe:
    """The listener's membership counters after its first step (every train of the t = 0 state
    enters then, a one-off that costs in proportion to the network), to leave them out; and
    the wall and CPU time from the listener's creation to its last step.

    Wraps the runner's listener class in this child process only; when the listener has no
    ``perf`` counters or no ``step`` the probe records nothing and the figure is left out.
    """

    def __init__(self):
        self.first = None
        self.clocks = None  # (wall, cpu) [s] at the listener's creation and its last step

    @classmethod
    def install(cls, runner) -> _FirstStepProbe:
        probe = cls()
        base = getattr(runner, "VirtualCouplingListener", None)
        if not isinstance(base, type):  # the runner changed: time the run without the probe
            return probe

        class Probed(base):
            def __init__(self, *args, **kwargs):
                probe.clocks = [(time.perf_counter(), time.process_time())] * 2
                super().__init__(*args, **kwargs)

            def step(self, t=0):
                done = super().step(t)
                probe.clocks[1] = (time.perf_counter(), time.process_time())
                if probe.first is None:
                    probe.first = {
                        "membership_events": getattr(self, "membership_events", None),
                        "membership_wall_s": getattr(self, "membership_wall_s", None),
                        "membership_vehicles": getattr(self, "membership_vehicles", None),
                    }
                return done

        Probed.__name__ = base.__name__
        runner.VirtualCouplingListener = Probed
        return probe

    def cpu_share(self) -> float | None:
        if self.clocks is None:
            return None
        (w0, c0), (w1, c1) = self.clocks
        return (c1 - c0) / (w1 - w0) if w1 > w0 else None

    def after_first_step(self, perf: dict) -> dict | None:
        first = self.first
        if first is None or None in first.values():
            return None
        return {
            "membership_events": perf["membership_events"] - first["membership_events"],
            "membership_wall_s": perf["membership_wall_s"] - first["membership_wall_s"],
            "membership_vehicles": perf["membership_vehicles"] - first["membership_vehicles"],
        }


# --- output ---------------------------------------------------------------------------------
def format_scale(results: dict) -> str:
    """The results as a table (times in ms of wall per simulated second)."""

    def f(x, w, p=1):
        return f"{x:{w}.{p}f}" if x is not None else f"{'-':>{w}}"

    head = (
        f"{'trains':>6} {'on net':>7} {'bare':>8} {'floor':>8} {'+reads':>8} {'no_vc':>8} "
        f"{'vc':>8} {'vc/bare':>8} {'floor/bare':>10} {'+reads/bare':>11} {'vc/floor':>8} "
        f"{'no_vc/bare':>10} {'vc/no_vc':>8} {'us/f-step':>9} {'vc x rt':>7} "
        f"{'memb ev/s':>9} {'ms/ev':>6} {'ms/ev>t0':>8} {'coll':>4} {'cpu':>4}"
    )
    lines = [head]
    for size, r in results.items():
        lines.append(
            f"{size:>6} {f(r['mean_trains'], 7)} {f(r['bare'], 8)} {f(r['floor'], 8)} "
            f"{f(r['floor_reads'], 8)} {f(r['no_vc'], 8)} {f(r['vc'], 8)} "
            f"{f(r['vc_over_bare'], 8, 2)} "
            f"{f(r['floor_over_bare'], 10, 2)}{'' if r['floor_exact'] else '*'} "
            f"{f(r['floor_reads_over_bare'], 11, 2)} "
            f"{f(r['vc_over_floor'], 8, 2)} {f(r['no_vc_over_bare'], 10, 2)} "
            f"{f(r['vc_over_no_vc'], 8, 2)} {f(r['us_per_follower_step'], 9, 2)} "
            f"{f(r['vc_realtime_factor'], 7)} {f(r['membership_events_per_sim_s'], 9, 2)} "
            f"{f(r['membership_ms_per_event'], 6, 2)} "
            f"{f(r['membership_ms_per_event_after_first_step'], 8, 2)} {r['collisions']:>4} "
            f"{f(r['min_cpu_share'], 4, 2)}"
        )
    any_r = next(iter(results.values()), None)
    if any_r is not None:
        lines.append(
            f"bare/no_vc/vc: ms of wall per simulated second over {any_r['sim_s']:g} sim s from "
            f"t = 0, best of {any_r['repeats']}; on net: mean trains on the network (bare run); "
            "us/f-step: (vc - no_vc) wall per follower-step, the controller's added cost; "
            "floor: SUMO with the VC run's commands replayed and nothing read, the least any "
            "setSpeed controller costs (* where the replay did not end where the VC run did); "
            "+reads: the floor plus every train's speed and odometer read each step; "
            "vc x rt: vc's real-time factor; memb ev/s: steps with trains entering or leaving "
            "per sim s; ms/ev: wall per such step (>t0: without the first step's mass entry); "
            "coll: collisions (max over no_vc and vc runs); cpu: lowest CPU share of a run "
            "(CPU time / wall; well below 1: the machine was busy with something else)"
        )
    return "\n".join(lines)


def scale_json(results: dict) -> str:
    """One line: ``{"<trains>": {"bare": ms, "no_vc": ms, "vc": ms, "us_per_follower_step":
    us, ...}, ...}``."""
    return json.dumps({str(size): r for size, r in results.items()})


if __name__ == "__main__":  # child entry point of _one
    print(json.dumps(_child(*sys.argv[1:6])))
