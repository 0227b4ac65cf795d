"""Discrete-time safety: the RBD constraint enforced on the next step's state (the "discrete"
formulation, beyond the paper).

The paper's HOCBF conditions (18)/(21) hold in continuous time; at a simulation step with
zero-order hold they let the true constraint gap >= safe gap slip by up to metres. Here the
constraint is imposed on the state after the step, exactly as the semi-implicit Euler update
(v' = v + (u - r) dt / M, p' = p + v' dt) will produce it, against the *worst* the predecessor
can do: braking at EB_{i-1} since its last received packet (age a) and through the step.

Both conditions are upper bounds on v' (hence on u):

- b1' - m(v', v_p') >= 0 with b1 = d - theta - d0 (15) and a margin
  m = k_m v + min(EB dt^2 / 2, v_p^2 / (2 EB)), k_m = (EB - SB) dt / (2 SB). Under Euler steps,
  service braking against a predecessor braking at EB loses (EB - SB) dt^2 / 2 of b1 per step,
  and the step in which the predecessor comes to rest loses up to v_p^2 / (2 EB) more; m
  shrinks by exactly as much, so the set {b1 >= m} is kept by braking at SB: the constraint
  stays feasible (recursively), and b1 >= m >= 0 is the RBD (5) with a margin that vanishes at
  standstill.
  Quadratic in v': v'^2/(2 SB) + (dt + k_m) v' <= C1.
- b2' >= 0 with b2 = d - d0 (16): linear, v' <= (p_p' - p - L - d0) / dt.

The follower's own braking is capped at EB_i (u >= r - M EB_i) so that, as a predecessor, it
never brakes harder than its follower assumes.
"""

from __future__ import annotations

import numpy as np

BOUNDARY_TOLERANCE_M = 1e-6


def worst_case_predecessor(
    position_m, speed_mps, age_s, emergency_brake, dt_s: float, extra_steps: int = 1
):
    """Predecessor state after the coming step if it brakes at EB from its last packet.

    The packet is ``age_s`` old; the predecessor then runs n = age/dt + ``extra_steps`` Euler
    steps at EB (``extra_steps=0``: its worst state now):
    v_n = max(v - n EB dt, 0), p_n = p + dt * sum_k max(v - k EB dt, 0). Returns (p_n, v_n).
    """
    n = np.rint(np.asarray(age_s) / dt_s) + float(extra_steps)
    dv = emergency_brake * dt_s
    k = np.minimum(n, np.floor(speed_mps / dv))  # steps with positive speed
    distance = dt_s * (k * speed_mps - dv * k * (k + 1.0) / 2.0)
    return position_m + distance, np.maximum(speed_mps - n * dv, 0.0)


def next_step_speed_bounds(
    gap_next_free_m, pred_speed_next_mps, follower_sb, pred_eb, d0_m, dt_s: float
):
    """Largest next speeds v' for b1' - m(v') >= 0 and b2' >= 0 [m/s] (-inf: none).

    ``gap_next_free_m`` = p_p' - p - L_{i-1}: the next gap if the follower stood still.
    """
    k_m = (pred_eb - follower_sb) * dt_s / (2.0 * follower_sb)
    pred_braking_m = pred_speed_next_mps**2 / (2.0 * pred_eb)
    c_m = np.minimum(pred_eb * dt_s * dt_s / 2.0, pred_braking_m)
    c1 = gap_next_free_m + pred_braking_m - d0_m - c_m
    lin = dt_s + k_m
    root = follower_sb * (-lin + np.sqrt(lin * lin + 2.0 * np.maximum(c1, 0.0) / follower_sb))
    # A follower standing exactly at d0 sits on the boundary; rounding must not make it
    # infeasible (1 um tolerance, far below any physical margin).
    v_rbd = np.where(c1 >= -BOUNDARY_TOLERANCE_M, root, -np.inf)
    c2 = gap_next_free_m - d0_m
    v_standstill = np.where(c2 >= -BOUNDARY_TOLERANCE_M, np.maximum(c2, 0.0) / dt_s, -np.inf)
    return v_rbd, v_standstill


def speed_bound_to_force(v_next_max_mps, speed_mps, resistance_n, mass_kg, dt_s: float):
    """u <= r + M (v'_max - v) / dt makes the Euler step end at or below v'_max [N]."""
    return np.where(
        v_next_max_mps >= 0.0,
        resistance_n + mass_kg * (v_next_max_mps - speed_mps) / dt_s,
        -np.inf,
    )
