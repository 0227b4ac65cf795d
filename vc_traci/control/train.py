"""Train model: parameters (Table I), Davis resistance (2), force limits (3), Euler update (1).

All quantities are SI: kg, m, s, N. Resistance coefficients are per unit mass (N/kg, N s/(m kg),
N s^2/(m^2 kg)) as in the paper's Table I; braking and traction rates are in m/s^2 (= N/kg).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from typing import NamedTuple

import numpy as np

from ..errors import ConfigError

# Ranges a rail vehicle's parameters lie in (SI): wider than any train, narrow enough to catch
# a unit slip (tonnes for kg) or a typo of exponents before it reaches the numerics.
PLAUSIBLE = {
    "mass_kg": (1e3, 1e8),
    "length_m": (1.0, 5000.0),
    "service_brake": (1e-3, 20.0),
    "emergency_brake": (1e-3, 20.0),
    "max_brake": (1e-3, 20.0),
    "max_traction": (1e-3, 20.0),
    "davis_c0": (0.0, 10.0),
    "davis_c1": (0.0, 10.0),
    "davis_c2": (0.0, 10.0),
}


@dataclass(frozen=True)
class TrainParams:
    """Physical parameters of one train; defaults are the paper's Table I.

    Validated on construction: a bad value raises :class:`ConfigError` naming the field.
    """

    mass_kg: float = 383_000.0
    length_m: float = 100.0
    davis_c0: float = 0.01176  # C0 [N/kg]
    davis_c1: float = 0.00077616  # C1 [N s/(m kg)]
    davis_c2: float = 1.6e-5  # C2 [N s^2/(m^2 kg)]
    service_brake: float = 1.5  # SB [m/s^2]
    emergency_brake: float = 1.8  # EB [m/s^2]
    max_brake: float = 2.0  # B [N/kg]
    max_traction: float = 2.0  # T [N/kg]

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ConfigError(f.name, f"must be a number, got {value!r}")
            if not math.isfinite(value):
                raise ConfigError(f.name, f"must be finite, got {value!r}")
        for name in ("mass_kg", "length_m", "service_brake", "emergency_brake"):
            if getattr(self, name) <= 0:
                raise ConfigError(name, f"must be > 0, got {getattr(self, name)!r}")
        for name in ("max_brake", "max_traction"):
            if getattr(self, name) <= 0:
                raise ConfigError(name, f"must be > 0, got {getattr(self, name)!r}")
        for name, (lo, hi) in PLAUSIBLE.items():
            value = getattr(self, name)
            if not lo <= value <= hi:
                raise ConfigError(name, f"{value!r} is not a train's (plausible: {lo:g}..{hi:g})")
        for name in ("davis_c0", "davis_c1", "davis_c2"):
            if getattr(self, name) < 0:
                raise ConfigError(name, f"must be >= 0, got {getattr(self, name)!r}")
        if self.max_brake < self.service_brake:
            # The RBD (6) assumes the follower can brake at SB; the force limit (3) must allow it.
            raise ConfigError(
                "max_brake",
                f"B = {self.max_brake} N/kg is below the service braking rate "
                f"SB = {self.service_brake} m/s^2 the spacing (6) relies on",
            )
        if self.emergency_brake < self.service_brake:
            raise ConfigError(
                "emergency_brake",
                f"EB = {self.emergency_brake} m/s^2 is below SB = {self.service_brake} m/s^2",
            )

    @classmethod
    def from_mapping(cls, data: dict, source: str | None = None, prefix: str = "") -> TrainParams:
        """Build from a TOML table; unknown keys and bad values name ``source`` and the field."""
        known = {f.name for f in fields(cls)}
        for key in data:
            if key not in known:
                raise ConfigError(
                    f"{prefix}{key}", f"unknown train parameter (known: {sorted(known)})", source
                )
        try:
            return cls(**data)
        except ConfigError as err:
            raise ConfigError(f"{prefix}{err.field}", err.problem, source) from None

    def as_dict(self) -> dict:
        return asdict(self)


def check_follower_pair(
    follower: TrainParams, predecessor: TrainParams, name: str = "", source: str | None = None
) -> None:
    """The RBD principle (6) needs SB_i < EB_{i-1}: the follower's service braking must be
    weaker than the predecessor's emergency braking. ``source``: the file that set them."""
    if follower.service_brake >= predecessor.emergency_brake:
        raise ConfigError(
            f"{name}service_brake",
            f"SB_i = {follower.service_brake} m/s^2 must be < EB_(i-1) = "
            f"{predecessor.emergency_brake} m/s^2 of the predecessor (paper, after (6))",
            source,
        )


class TrainArrays(NamedTuple):
    """Parameters of many trains as arrays (one entry per train), for batched math."""

    mass_kg: np.ndarray
    length_m: np.ndarray
    davis_c0: np.ndarray
    davis_c1: np.ndarray
    davis_c2: np.ndarray
    service_brake: np.ndarray
    emergency_brake: np.ndarray
    max_brake: np.ndarray
    max_traction: np.ndarray

    @classmethod
    def stack(cls, trains: list[TrainParams] | tuple[TrainParams, ...]) -> TrainArrays:
        return cls(*(np.array([getattr(t, f) for t in trains], dtype=float) for f in cls._fields))

    def take(self, index: np.ndarray) -> TrainArrays:
        return TrainArrays(*(a[index] for a in self))

    def __len__(self) -> int:  # type: ignore[override]
        return len(self.mass_kg)


def davis_resistance(speed_mps, mass_kg, c0, c1, c2):
    """Running resistance r = (C0 + C1 v + C2 v^2) M  [N]   (2).

    C0 (starting resistance) is kept at every speed; the paper allows neglecting it above 3 m/s.
    """
    return (c0 + speed_mps * (c1 + c2 * speed_mps)) * mass_kg


def resistance(speed_mps, trains: TrainArrays):
    """Davis resistance (2) of each train in ``trains`` at its speed [N]."""
    return davis_resistance(
        speed_mps, trains.mass_kg, trains.davis_c0, trains.davis_c1, trains.davis_c2
    )


def step_work(speed_mps, speed_next_mps, dt_s: float, trains: TrainArrays):
    """Work at the wheel over one step [J]: ``(traction, braking)``, each >= 0.

    The force that takes each train from v to v' in one step of (1) against its Davis
    resistance (2) at v is u = M (v' - v) / dt + R(v); the step's distance is v' dt (SUMO's
    Euler update). Traction work is max(u, 0) v' dt, braking work max(-u, 0) v' dt (the
    energy the brakes take from the train: regenerative braking recovers a share of it).
    A NaN speed (a train not there the step before) does no work."""
    u = trains.mass_kg * (speed_next_mps - speed_mps) / dt_s + resistance(speed_mps, trains)
    step = np.where(np.isfinite(u), u * speed_next_mps * dt_s, 0.0)
    return np.maximum(step, 0.0), np.maximum(-step, 0.0)


def force_limits(trains: TrainArrays) -> tuple[np.ndarray, np.ndarray]:
    """Control limits (3): -M B <= u <= M T  [N]."""
    return -trains.mass_kg * trains.max_brake, trains.mass_kg * trains.max_traction


def acceleration(force_n, speed_mps, trains: TrainArrays):
    """Longitudinal dynamics (1)/(8): dv/dt = (u - r(v)) / M  [m/s^2]."""
    return (force_n - resistance(speed_mps, trains)) / trains.mass_kg


def next_speed(speed_mps, accel_mps2, dt_s: float):
    """The speed after one Euler step of (1): v_new = max(v + a dt, 0) (a train does not roll
    backwards) [m/s]. NaN stays NaN."""
    return np.maximum(speed_mps + accel_mps2 * dt_s, 0.0)


def euler_step(position_m, speed_mps, accel_mps2, dt_s: float):
    """One semi-implicit Euler step exactly as SUMO updates a vehicle.

    v_new = :func:`next_speed`, x_new = x + v_new dt.
    Returns (x_new, v_new, realised acceleration (v_new - v) / dt).
    """
    v_new = next_speed(speed_mps, accel_mps2, dt_s)
    return position_m + v_new * dt_s, v_new, (v_new - speed_mps) / dt_s
