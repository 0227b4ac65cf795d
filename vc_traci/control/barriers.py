"""High Order Control Barrier Functions (15)-(21) written as upper bounds on the force u.

Both HOCBF constraints have a negative coefficient of u, so each is an upper bound
``u <= ub`` (the notes to the paper explain why); all functions work on arrays over followers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ConfigError

CLASS_K_KINDS = ("square", "signed_square", "linear")


@dataclass(frozen=True)
class ClassK:
    """The class-K function alpha used in (17) and (19), with its derivative.

    - ``square``: alpha(b) = k b^2, the paper's choice (k = 1). Not an extended class-K function:
      alpha(b) > 0 for b < 0, so it does not pull a state that left the safe set back.
    - ``signed_square``: alpha(b) = k b|b|, sign-preserving (extended class K).
    - ``linear``: alpha(b) = k b.
    """

    kind: str = "square"
    gain: float = 1.0

    def __post_init__(self) -> None:
        if self.kind not in CLASS_K_KINDS:
            raise ConfigError("class_k", f"must be one of {CLASS_K_KINDS}, got {self.kind!r}")
        if not (isinstance(self.gain, (int, float)) and self.gain > 0 and np.isfinite(self.gain)):
            raise ConfigError("class_k_gain", f"must be a finite number > 0, got {self.gain!r}")

    def alpha(self, b):
        # The gain multiplication is skipped at k = 1 (the default): this runs every step.
        if self.kind == "square":
            out = b * b
        elif self.kind == "signed_square":
            out = b * np.abs(b)
        else:
            out = b
        return out if self.gain == 1.0 else self.gain * out

    def dalpha(self, b):
        """d alpha / d b."""
        if self.kind == "square":
            return 2.0 * self.gain * b
        if self.kind == "signed_square":
            return 2.0 * self.gain * np.abs(b)
        return np.full_like(np.asarray(b, dtype=float), self.gain)


def barrier_b1(gap_m, braking_difference_m, d0_m):
    """b1 = d_hat - theta_hat - d0   (15); relative degree 1 in u (for v_i > 0)."""
    return gap_m - braking_difference_m - d0_m


def barrier_b2(gap_m, d0_m):
    """b2 = d_hat - d0   (16); relative degree 2 in u."""
    return gap_m - d0_m


def rbd_barrier_bound(
    b1,
    follower_speed_mps,
    resistance_n,
    mass_kg,
    service_brake,
    pred_speed_mps,
    pred_accel_mps2,
    pred_emergency_brake,
    alpha: ClassK,
):
    """Upper bound on u from the first-order HOCBF on b1, constraint (18).

    (18) reads g u <= h with g = v_i / (M SB) >= 0 and
    h = (r / (M SB) - 1) v_i + (a_{i-1} / EB_{i-1} + 1) v_{i-1} + alpha(b1).
    For v_i > 0 the bound is h / g; at v_i = 0 the constraint has no u term and holds
    (ub = +inf) or fails for every u (ub = -inf) depending on the sign of h.
    Works on arrays (one entry per follower).
    Returns ``(ub_n, g, h)`` so callers can check the constraint itself.
    """
    msb = mass_kg * service_brake
    g = follower_speed_mps / msb
    h = (
        (resistance_n / msb - 1.0) * follower_speed_mps
        + (pred_accel_mps2 / pred_emergency_brake + 1.0) * pred_speed_mps
        + alpha.alpha(b1)
    )
    # g below 1e-12 (v below ~1e-6 m/s) counts as standstill; it also keeps h / g finite.
    moving = g > 1e-12
    ub = np.where(h >= 0.0, np.inf, -np.inf)
    np.divide(h, g, out=ub, where=moving)
    return ub, g, h


def standstill_barrier_bound(
    b2, follower_speed_mps, resistance_n, mass_kg, pred_speed_mps, pred_accel_mps2, alpha: ClassK
):
    """Upper bound on u from the second-order HOCBF on b2, constraint (21)/(19)-(20).

    With psi0 = b2, psi1 = b2' + alpha(b2), the condition psi1' + alpha(psi1) >= 0 is
    -u/M + r/M + a_{i-1} + alpha'(b2) (v_{i-1} - v_i) + alpha(v_{i-1} - v_i + alpha(b2)) >= 0;
    for alpha(b) = b^2 this is exactly (21). Returns ``ub = r + M (a_{i-1} + ...)`` [N].
    """
    rel_speed = pred_speed_mps - follower_speed_mps  # b2' = v_hat_{i-1} - v_i
    psi1 = rel_speed + alpha.alpha(b2)
    return resistance_n + mass_kg * (
        pred_accel_mps2 + alpha.dalpha(b2) * rel_speed + alpha.alpha(psi1)
    )
