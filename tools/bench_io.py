#!/usr/bin/env python3
"""How to read SUMO each step: plain getters, subscriptions or one context subscription.

Reads what the listener reads of every vehicle each step (speed, odometer, route id, route
index) and times SUMO's step and the read separately, per variant, on the same simulation:

    python tools/bench_io.py SCENARIO.sumocfg [STEPS]

(e.g. a scenario written by ``vc_traci bench-scale --keep DIR``). The listener uses getters on
libsumo because they win here (docs/benchmarks.md).
"""

from __future__ import annotations

import sys
import time

import libsumo as ls
import numpy as np
import sumolib


def _columns(rows, c, n):
    """The four columns from subscription results (as the subscription reader does)."""
    return (
        np.fromiter((x[c.VAR_SPEED] for x in rows), float, n),
        np.fromiter((x[c.VAR_DISTANCE] for x in rows), float, n),
        [x[c.VAR_ROUTE_ID] for x in rows],
        np.fromiter((x[c.VAR_ROUTE_INDEX] for x in rows), float, n),
    )


def main(cfg: str, steps: int = 50) -> None:
    ls.start([sumolib.checkBinary("sumo"), "-c", cfg, "--no-step-log", "--no-warnings"])
    for _ in range(20):
        ls.simulationStep()
    c = ls.constants
    variables = [c.VAR_SPEED, c.VAR_DISTANCE, c.VAR_ROUTE_ID, c.VAR_ROUTE_INDEX]
    ids = list(ls.vehicle.getIDList())
    n = len(ids)
    raw = ls._libsumo

    def getters():
        return (
            np.fromiter(map(raw.vehicle_getSpeed, ids), float, n),
            np.fromiter(map(raw.vehicle_getDistance, ids), float, n),
            list(map(raw.vehicle_getRouteID, ids)),
            np.fromiter(map(raw.vehicle_getRouteIndex, ids), float, n),
        )

    def subscriptions():
        res = ls.vehicle.getAllSubscriptionResults()
        return _columns([res[v] for v in ids], c, n)

    def context():
        res = ls.vehicle.getContextSubscriptionResults(ids[0])
        rows = [res[v] for v in ids if v in res]
        return _columns(rows, c, len(rows))

    def timed(read):
        step_s = read_s = 0.0
        for _ in range(steps):
            t0 = time.perf_counter()
            ls.simulationStep()
            t1 = time.perf_counter()
            read()
            step_s += t1 - t0
            read_s += time.perf_counter() - t1
        return 1e3 * step_s / steps, 1e3 * read_s / steps

    results = {"bare": timed(lambda: None), "getters": timed(getters)}
    for v in ids:
        ls.vehicle.subscribe(v, variables)
    results["subscriptions"] = timed(subscriptions)
    for v in ids:
        ls.vehicle.unsubscribe(v)
    ls.vehicle.subscribeContext(ids[0], c.CMD_GET_VEHICLE_VARIABLE, 1e7, variables)
    results["context subscription"] = timed(context)
    ls.close()
    print(f"{n} vehicles, {steps} steps per variant; ms per step")
    for name, (step_ms, read_ms) in results.items():
        print(
            f"{name:22s} SUMO step {step_ms:7.2f}  read {read_ms:6.2f}  "
            f"total {step_ms + read_ms:7.2f}  (read {1e3 * read_ms / n:5.2f} us per vehicle)"
        )


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 50)
