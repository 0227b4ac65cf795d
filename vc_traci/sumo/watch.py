"""Stopping a run that cannot go on: nothing has moved anywhere for ``deadlock_after_s``.

Reads the positions the listener already has (no extra SUMO calls). Every step, each vehicle on
the network is compared with where it stood when the quiet spell began; any of them more than
``MOVED_M`` away, a vehicle entering or leaving the network, or a scheduled departure time
passing starts the spell again. A dwelling train does not move, so a dwell longer than
``deadlock_after_s`` while some other train moves is no deadlock, and trains that wait for a
departure time in the future are not on the network: an empty network is no deadlock unless
trains whose departure time has passed are still waiting to be inserted.
"""

from __future__ import annotations

import numpy as np

from ..config import Scenario
from . import kernels as rk
from .plugin import VirtualCouplingListener

MOVED_M = 0.1  # a vehicle this far [m] from where the quiet spell began has moved
EXAMPLES = 3  # trains named in the deadlock message
LISTED = 50  # trains listed in summary.json's "deadlock"


def _within(pos: np.ndarray, anchor: np.ndarray, tolerance_m: float) -> bool:
    if rk.AVAILABLE:
        return rk.all_within(pos, anchor, tolerance_m)
    return bool((np.abs(pos - anchor) <= tolerance_m).all())


class MotionWatch:
    def __init__(self, listener: VirtualCouplingListener, scenario: Scenario, after_s: float):
        self.vc, self.after_s = listener, float(after_s)
        self._departs = sorted(
            (info.depart, vid) for vid, info in scenario.vehicles.items() if info.depart is not None
        )
        self._passed = 0  # scheduled departures at or before now
        self._anchor = np.zeros(0)
        self._version = -1
        self.quiet_since = 0.0
        self.message: str | None = None
        self.details: dict | None = None

    def _waiting(self) -> list[str]:
        """Vehicles whose departure time has passed that are not inserted yet."""
        seen = self.vc.base_m
        return [vid for _, vid in self._departs[: self._passed] if vid not in seen]

    def update(self) -> bool:
        """True when the run is deadlocked (then ``message`` and ``details`` say how)."""
        vc, t = self.vc, self.vc.time_s
        while self._passed < len(self._departs) and self._departs[self._passed][0] <= t + 1e-9:
            self.quiet_since = max(self.quiet_since, self._departs[self._passed][0])
            self._passed += 1
        pos = vc.position
        if self._version != vc.membership_version:
            self._version = vc.membership_version
            self._anchor, self.quiet_since = pos.copy(), t
            return False
        if pos.size and not _within(pos, self._anchor, MOVED_M):  # NaN: moved
            self._anchor, self.quiet_since = pos.copy(), t
            return False
        if t - self.quiet_since < self.after_s - 1e-9:
            return False
        waiting = self._waiting()
        if not pos.size and not waiting:
            self.quiet_since = t  # nothing on the network: waiting for later departures
            return False
        self._report(t, waiting)
        return True

    def _report(self, t: float, waiting: list[str]) -> None:
        vc = self.vc
        try:
            edges = vc.io.roads()
        except Exception:  # noqa: BLE001 - a report must not fail on SUMO's state
            edges = []
        if len(edges) != len(vc.ids):
            edges = [None] * len(vc.ids)
        stuck = [
            {"train": vid, "edge": edge, "position_m": round(float(p), 3)}
            for vid, edge, p in zip(vc.ids, edges, vc.position.tolist(), strict=False)
        ]
        quiet = t - self.quiet_since
        examples = [f"{s['train']!r} on edge {s['edge']}" for s in stuck[:EXAMPLES]]
        examples += [f"{v!r} waiting to be inserted" for v in waiting[: EXAMPLES - len(examples)]]
        more = len(stuck) + len(waiting) - len(examples)
        n = len(vc.ids)
        what = f"{n} train{'s' if n != 1 else ''} on the network"
        if waiting:
            what += f", {len(waiting)} waiting to be inserted"
        self.message = (
            f"deadlock: no train has moved for {quiet:.0f} s at t = {t:.1f} s ({what}, e.g. "
            + ", ".join(examples)
            + (f", and {more} more" if more > 0 else "")
            + ")"
        )
        self.details = {
            "at_s": t,
            "quiet_since_s": self.quiet_since,
            "trains_on_network": n,
            "waiting_to_be_inserted": waiting[:LISTED],
            "trains": stuck[:LISTED],
        }
