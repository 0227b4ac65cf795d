"""SUMO's own cost of the trains vc_traci commands: record every command a run sends to SUMO,
then replay the commands into a fresh SUMO that reads nothing back.

The replay's wall time is a floor for any controller that drives SUMO's trains through
``setSpeed``. It holds SUMO's work for the commanded trains, which look further ahead than
SUMO-driven ones because they pass red signals, plus the commands themselves. Reads, the
control step and the outputs are all left out. ``vc_traci bench-scale`` times it beside the
bare loop and the VC run.

SUMO is deterministic, so a replay of the same commands at the same steps gives the same run.
:func:`odometer_sum`, taken at the end of both, shows it.
"""

from __future__ import annotations

import contextlib
import time

import numpy as np

from .vehicle_io import direct

# Every call by which the listener changes a vehicle in SUMO (vehicle domain).
COMMANDS = ("setSpeed", "setSpeedMode", "replaceStop", "setRoute", "setBusStop", "setColor")


class CommandLog:
    """The commands of a run, by step: ``by_step[k]`` lists ``(name, args)`` sent after SUMO's
    step k (at simulation time k dt)."""

    def __init__(self, dt_s: float):
        self.dt_s = float(dt_s)
        self.by_step: dict[int, list[tuple[str, tuple]]] = {}
        self.odometer_sum_m: float | None = None  # at the end of the recorded run

    def add(self, t_s: float, name: str, args: tuple) -> None:
        self.by_step.setdefault(round(t_s / self.dt_s), []).append((name, args))

    def __len__(self) -> int:
        return sum(map(len, self.by_step.values()))


def odometer_sum(api) -> float:
    """Sum of the odometers [m] of every vehicle on the network (a run's fingerprint)."""
    get = api.vehicle.getDistance
    return float(sum(get(v) for v in api.vehicle.getIDList()))


@contextlib.contextmanager
def recording(api, log: CommandLog):
    """Record every :data:`COMMANDS` call made through ``api`` (libsumo) into ``log``, and the
    network's :func:`odometer_sum` when the simulation is closed. The patched functions are
    restored on exit."""
    vehicle, raw = api.vehicle, getattr(api, "_libsumo", None)
    now = api.simulation.getTime
    saved = [(vehicle, name, getattr(vehicle, name)) for name in COMMANDS]
    if raw is not None and hasattr(raw, "vehicle_setSpeed"):  # the reader's direct setter
        saved.append((raw, "vehicle_setSpeed", raw.vehicle_setSpeed))
    saved.append((api, "close", api.close))

    def recorder(name, fn):
        def call(*args):
            log.add(now(), name, args)
            return fn(*args)

        return call

    def close(*args, **kwargs):
        log.odometer_sum_m = odometer_sum(api)
        return saved[-1][2](*args, **kwargs)

    for owner, attr, fn in saved[:-1]:
        setattr(owner, attr, recorder(attr.removeprefix("vehicle_"), fn))
    api.close = close
    try:
        yield log
    finally:
        for owner, attr, fn in saved:
            setattr(owner, attr, fn)


def replay(api, log: CommandLog, end_s: float, read_states: bool = False) -> dict:
    """Step the started simulation ``api`` to ``end_s``, sending after each step the commands
    ``log`` holds for it and reading nothing; with ``read_states``, reading the speed and the
    odometer of every vehicle on the network after each step (what any controller of all of
    them must know, by the cheapest libsumo getters). Returns ``wall_s`` and ``cpu_s`` of the
    loop, ``sim_s`` and the end's :func:`odometer_sum` (``odometer_sum_m``)."""
    send = {name: getattr(api.vehicle, name) for name in COMMANDS}
    send["setSpeed"] = direct(api, "vehicle", "setSpeed")  # as the listener's reader sends it
    speed, odometer = direct(api, "vehicle", "getSpeed"), direct(api, "vehicle", "getDistance")
    ids = api.vehicle.getIDList
    by_step, step_s = log.by_step, log.dt_s
    sim = api.simulation
    k = round(sim.getTime() / step_s)
    last = round(end_s / step_s)
    wall0, cpu0 = time.perf_counter(), time.process_time()
    while k < last:
        api.simulationStep()
        k += 1
        for name, args in by_step.get(k, ()):
            send[name](*args)
        if read_states:
            on = ids()
            np.fromiter(map(speed, on), float, len(on))
            np.fromiter(map(odometer, on), float, len(on))
    wall_s, cpu_s = time.perf_counter() - wall0, time.process_time() - cpu0
    return {
        "wall_s": wall_s,
        "cpu_s": cpu_s,
        "sim_s": sim.getTime(),
        "odometer_sum_m": odometer_sum(api),
    }
