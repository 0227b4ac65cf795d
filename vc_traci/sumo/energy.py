"""Energy at the wheel of every train in a run: traction and braking work, step by step.

Every step the speeds already read for every tracked vehicle give each train's force
(:func:`vc_traci.control.train.step_work`, the Davis model of the scenario's ``[train]`` /
``[trains.<vType>]``): followers and SUMO's own trains alike. Per-train sums survive the
fleet's row changes (a train that leaves keeps its sums).
"""

from __future__ import annotations

import numpy as np

from ..control import train

J_PER_KWH = 3.6e6


BATCH_STEPS = 512  # speeds are kept this many steps and worked through in one call


class EnergyMeter:
    """Traction and braking work [J] and distance [m] of every train, over the run.

    Each step only keeps the speeds; they are worked through in batches of steps (one
    vectorised call, :data:`BATCH_STEPS`), and whenever the fleet's rows change."""

    def __init__(self, listener):
        self.vc = listener
        self._version = -1
        self._ids: list[str] = []
        self._physics = None
        self._prev = np.zeros(0)
        self._speeds: list[np.ndarray] = []  # this batch's speeds, one array a step
        self._sums = np.zeros((0, 3))  # traction J, braking J, distance m; per row
        self._done: dict[str, np.ndarray] = {}  # sums of every train seen, by id

    def _work_through(self) -> None:
        """Add the kept steps' work to the rows' sums."""
        if not self._speeds:
            return
        v = np.vstack([self._prev[None, :], *self._speeds])
        traction, braking = train.step_work(v[:-1], v[1:], self.vc.dt_s, self._physics)
        self._sums[:, 0] += traction.sum(axis=0)
        self._sums[:, 1] += braking.sum(axis=0)
        self._sums[:, 2] += np.where(np.isfinite(v[:-1]), v[1:] * self.vc.dt_s, 0.0).sum(axis=0)
        self._prev, self._speeds = v[-1].copy(), []

    def _rows(self) -> None:
        """Rebuild the rows from the fleet's (rare: at a membership change)."""
        self._work_through()
        vc = self.vc
        for vid, sums in zip(self._ids, self._sums, strict=True):
            self._done[vid] = sums.copy()
        prev = dict(zip(self._ids, self._prev.tolist(), strict=True))
        self._ids = list(vc.ids)
        self._physics = train.TrainArrays.stack([vc.train_of[v] for v in self._ids])
        self._sums = np.array([self._done.get(v, np.zeros(3)) for v in self._ids]).reshape(-1, 3)
        self._prev = np.array([prev.get(v, np.nan) for v in self._ids], dtype=float)
        self._version = self.vc.membership_version

    def update(self) -> None:
        vc = self.vc
        if self._version != vc.membership_version or len(vc.ids) != len(self._ids):
            self._rows()
        if not self._ids:
            return
        v = vc.speed
        if len(v) != len(self._ids):
            return  # speeds of another row set this step: skip it
        self._speeds.append(np.array(v, dtype=float))
        if len(self._speeds) >= BATCH_STEPS:
            self._work_through()

    def per_train(self) -> dict[str, np.ndarray]:
        self._work_through()
        out = dict(self._done)
        out.update({vid: s.copy() for vid, s in zip(self._ids, self._sums, strict=True)})
        return out

    def summary(self, regen_efficiency: float) -> dict:
        """summary.json's ``energy``: traction and braking work [kWh], the net (traction less
        the share of braking recovered), train-km, and each per train-km; per train too."""
        trains = self.per_train()
        total = np.sum(list(trains.values()), axis=0) if trains else np.zeros(3)
        traction, braking = total[0] / J_PER_KWH, total[1] / J_PER_KWH
        km = total[2] / 1000.0
        net = traction - regen_efficiency * braking

        def per_km(x):
            return x / km if km > 0 else None

        return {
            "traction_kwh": traction,
            "braking_kwh": braking,
            "regen_efficiency": regen_efficiency,
            "net_kwh": net,
            "train_km": km,
            "traction_kwh_per_train_km": per_km(traction),
            "braking_kwh_per_train_km": per_km(braking),
            "net_kwh_per_train_km": per_km(net),
            "trains": {
                vid: {
                    "traction_kwh": s[0] / J_PER_KWH,
                    "braking_kwh": s[1] / J_PER_KWH,
                    "km": s[2] / 1000.0,
                }
                for vid, s in trains.items()
            },
        }
