"""Per step cost of reading speed, odometer, route id and route index of every vehicle."""
import sys, time
import libsumo as ls, sumolib
import numpy as np
cfg = sys.argv[1]
ls.start([sumolib.checkBinary("sumo"), "-c", cfg, "--no-step-log", "--no-warnings", "--time-to-teleport", "-1"])
for _ in range(20): ls.simulationStep()
C = ls.constants
VARS = [C.VAR_SPEED, C.VAR_DISTANCE, C.VAR_ROUTE_ID, C.VAR_ROUTE_INDEX]
ids = list(ls.vehicle.getIDList()); n = len(ids)
L = ls._libsumo
def getters():
    s = np.fromiter(map(L.vehicle_getSpeed, ids), float, n); d = np.fromiter(map(L.vehicle_getDistance, ids), float, n)
    r = list(map(L.vehicle_getRouteID, ids)); i = np.fromiter(map(L.vehicle_getRouteIndex, ids), float, n)
def timed(fn, steps=50):
    t_step = t_read = 0.0
    for _ in range(steps):
        t0 = time.perf_counter(); ls.simulationStep(); t1 = time.perf_counter(); fn(); t2 = time.perf_counter()
        t_step += t1 - t0; t_read += t2 - t1
    return t_step / steps * 1e3, t_read / steps * 1e3
res = {}
res["bare"] = timed(lambda: None)
res["getters"] = timed(getters)
for v in ids: ls.vehicle.subscribe(v, VARS)
def subs():
    r = ls.vehicle.getAllSubscriptionResults(); rows = [r[v] for v in ids]
    s = np.fromiter((x[C.VAR_SPEED] for x in rows), float, n); d = np.fromiter((x[C.VAR_DISTANCE] for x in rows), float, n)
    rid = [x[C.VAR_ROUTE_ID] for x in rows]; i = np.fromiter((x[C.VAR_ROUTE_INDEX] for x in rows), float, n)
res["subscriptions"] = timed(subs)
for v in ids: ls.vehicle.unsubscribe(v)
ego = ids[0]
ls.vehicle.subscribeContext(ego, C.CMD_GET_VEHICLE_VARIABLE, 1e7, VARS)
def ctx():
    r = ls.vehicle.getContextSubscriptionResults(ego); rows = [r[v] for v in ids if v in r]
    s = np.fromiter((x[C.VAR_SPEED] for x in rows), float, len(rows))
    d = np.fromiter((x[C.VAR_DISTANCE] for x in rows), float, len(rows))
    rid = [x[C.VAR_ROUTE_ID] for x in rows]; i = np.fromiter((x[C.VAR_ROUTE_INDEX] for x in rows), float, len(rows))
res["context subscription"] = timed(ctx)
print(f"{n} vehicles")
for k, (a, b) in res.items():
    print(f"{k:22s} SUMO step {a:7.2f} ms  read {b:6.2f} ms  total {a+b:7.2f} ms  read {b*1e3/n:5.2f} us/vehicle")
ls.close()
