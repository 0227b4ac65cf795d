"""How the listener reads SUMO each step: plain getters (libsumo) or subscriptions (traci).

Measured on libsumo 1.28 (``vc_traci bench-scale``, docs/benchmarks.md): a getter costs
~0.16 us, while subscribing 7 variables of every vehicle roughly doubles SUMO's own step and
``getAllSubscriptionResults`` plus walking its dicts costs 2-5 us per vehicle-step. Through
traci's socket each getter is a round trip, so there subscriptions win by far. Both readers
return the same values (SUMO's state after the step); only their cost differs.

Each step the listener needs speed, odometer, route id and route index of every tracked vehicle
(route id and index only of the vehicles that can be rerouted, where the loop knows which),
and SUMO's leader of each follower; acceleration only where the listener cannot compute it from
two steps' speeds (a vehicle that just came). Edge and lane position are read only where needed
(a trajectory sample, a route change, a coupling check).
"""

from __future__ import annotations

from functools import partial
from itertools import repeat

import numpy as np


class VehicleGone(LookupError):
    """A tracked vehicle is not known to SUMO any more (removed by another client)."""


def constants(api):
    return api.constants if hasattr(api, "constants") else __import__("traci").constants


def is_libsumo(api) -> bool:
    return getattr(api, "__name__", "").split(".")[0] == "libsumo"


def direct(api, domain: str, name: str):
    """``api.<domain>.<name>``, as libsumo's compiled function where there is one.

    libsumo's Python wrappers (``vehicle.getSpeed`` ...) only forward to the compiled
    functions of ``libsumo._libsumo``; calling those directly saves a Python call per value
    (~0.1 us, at 4-6 values per vehicle-step). traci has none: its own function is returned."""
    raw = getattr(api, "_libsumo", None)
    fn = getattr(raw, f"{domain}_{name}", None) if raw is not None else None
    return fn if fn is not None else getattr(getattr(api, domain), name)


class GetterReader:
    """libsumo: one getter per value needed, no subscriptions."""

    subscribes = False

    def __init__(self, api):
        # (The compiled getLeader returns ("", -1) instead of None without a leader; the
        # listener treats both as "no leader".)
        get = partial(direct, api)

        self._speed, self._distance = get("vehicle", "getSpeed"), get("vehicle", "getDistance")
        self._accel = get("vehicle", "getAcceleration")
        self._route_id, self._route_index = (
            get("vehicle", "getRouteID"),
            get("vehicle", "getRouteIndex"),
        )
        self._road, self._lane_pos = get("vehicle", "getRoadID"), get("vehicle", "getLanePosition")
        self._leader = get("vehicle", "getLeader")
        self.junction_foes = get("vehicle", "getJunctionFoes")
        self.next_signals = get("vehicle", "getNextTLS")
        self.speed_of = self._speed
        self._tls_state = self.signal_state = get("trafficlight", "getRedYellowGreenState")
        self.set_speed = get("vehicle", "setSpeed")
        self._unknown = api.TraCIException
        self._ids: list[str] = []

    def track(self, vid: str) -> None:
        pass

    def watch_leader(self, vid: str, distance_m: float) -> None:
        pass

    def watch_signal(self, tls: str) -> None:
        pass

    def read(self, ids: list[str], route_ids_of=None):
        """(speed [m/s], odometer [m], route ids, route indices) of ``ids``; route id and index
        only of ``route_ids_of`` (a subset of ``ids``, in their order) where given."""
        self._ids = ids
        n = len(ids)
        try:
            speed = np.fromiter(map(self._speed, ids), float, n)
        except self._unknown as err:  # (the first read of the step: the others succeed)
            raise VehicleGone(str(err)) from err
        distance = np.fromiter(map(self._distance, ids), float, n)
        some = ids if route_ids_of is None else route_ids_of
        route_ids = list(map(self._route_id, some))
        index = np.fromiter(map(self._route_index, some), float, len(some))
        return speed, distance, route_ids, index

    def accel(self, ids, rows) -> np.ndarray:
        """Acceleration [m/s^2] of ``ids`` (at ``rows`` of the last read)."""
        return np.fromiter(map(self._accel, ids), float, len(ids))

    def road(self, row: int, vid: str) -> str:
        return self._road(vid)

    def lane_pos(self, row: int, vid: str) -> float:
        return self._lane_pos(vid)

    def roads(self) -> list[str]:
        return list(map(self._road, self._ids))

    def lane_positions(self) -> np.ndarray:
        return np.fromiter(map(self._lane_pos, self._ids), float, len(self._ids))

    def leaders(self, fids, rows, distance_m: float) -> list:
        return list(map(self._leader, fids, repeat(distance_m)))

    def signal_states(self, tls: list[str]) -> list[str]:
        return list(map(self._tls_state, tls))


class SubscriptionReader:
    """traci (sumo-gui, a user's own TraCI loop): every value through subscriptions."""

    subscribes = True

    def __init__(self, api):
        self.api = api
        c = self.c = constants(api)
        self.vars = [
            c.VAR_SPEED,
            c.VAR_DISTANCE,
            c.VAR_ACCELERATION,
            c.VAR_ROAD_ID,
            c.VAR_LANEPOSITION,
            c.VAR_ROUTE_ID,
            c.VAR_ROUTE_INDEX,
        ]
        self.rows: list[dict] = []

    def track(self, vid: str) -> None:
        self.api.vehicle.subscribe(vid, self.vars)

    @property
    def set_speed(self):
        return self.api.vehicle.setSpeed

    def watch_leader(self, vid: str, distance_m: float) -> None:
        self.api.vehicle.subscribeLeader(vid, distance_m)

    def watch_signal(self, tls: str) -> None:
        self.api.trafficlight.subscribe(tls, [self.c.TL_RED_YELLOW_GREEN_STATE])

    def junction_foes(self, vid: str, distance_m: float) -> list:
        return self.api.vehicle.getJunctionFoes(vid, distance_m)

    def speed_of(self, vid: str) -> float:
        return self.api.vehicle.getSpeed(vid)

    def next_signals(self, vid: str) -> list:
        return self.api.vehicle.getNextTLS(vid)

    def read(self, ids: list[str], route_ids_of=None):
        res = self.api.vehicle.getAllSubscriptionResults()
        c = self.c
        try:
            rows = self.rows = [res[v] for v in ids]
        except KeyError as err:  # no results: the vehicle is gone
            raise VehicleGone(str(err)) from err
        n = len(rows)
        speed = np.fromiter((r[c.VAR_SPEED] for r in rows), float, n)
        distance = np.fromiter((r[c.VAR_DISTANCE] for r in rows), float, n)
        self._accel_all = np.fromiter((r[c.VAR_ACCELERATION] for r in rows), float, n)
        some = rows if route_ids_of is None else [res[v] for v in route_ids_of]
        route_ids = [r[c.VAR_ROUTE_ID] for r in some]
        index = np.fromiter((r[c.VAR_ROUTE_INDEX] for r in some), float, len(some))
        return speed, distance, route_ids, index

    def accel(self, ids, rows) -> np.ndarray:
        return self._accel_all[rows]

    def road(self, row: int, vid: str) -> str:
        return self.rows[row][self.c.VAR_ROAD_ID]

    def lane_pos(self, row: int, vid: str) -> float:
        return self.rows[row][self.c.VAR_LANEPOSITION]

    def roads(self) -> list[str]:
        return [r[self.c.VAR_ROAD_ID] for r in self.rows]

    def lane_positions(self) -> np.ndarray:
        return np.array([r[self.c.VAR_LANEPOSITION] for r in self.rows], dtype=float)

    def leaders(self, fids, rows, distance_m: float) -> list:
        leader, res = self.c.VAR_LEADER, self.rows
        return [res[r].get(leader) for r in rows]

    def signal_states(self, tls: list[str]) -> list[str]:
        res = self.api.trafficlight.getAllSubscriptionResults()
        var = self.c.TL_RED_YELLOW_GREEN_STATE
        return [res[t][var] for t in tls]

    def signal_state(self, tls: str) -> str:
        return self.signal_states([tls])[0]


def make_reader(api, io: str = "auto"):
    """``auto``: getters on libsumo, subscriptions elsewhere; or ``getters`` / ``subscriptions``."""
    if io == "auto":
        io = "getters" if is_libsumo(api) else "subscriptions"
    if io == "getters":
        return GetterReader(api)
    if io == "subscriptions":
        return SubscriptionReader(api)
    raise ValueError(f"io must be 'auto', 'getters' or 'subscriptions', got {io!r}")
