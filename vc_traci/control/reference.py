"""Reference control: reference acceleration (11), delay-aware switch (12), saturation (13)."""

from __future__ import annotations

import numpy as np


def reference_acceleration(
    deviation_m, pred_speed_mps, follower_speed_mps, pred_accel_mps2, eps_c_s
):
    """a*_i = 2/eps_c * delta_i + 2/eps_c * (v_{i-1} - v_i) + a_{i-1}  [m/s^2]   (11).

    Solves (10): over the convergence time eps_c, with the predecessor keeping its acceleration,
    the spacing deviation delta_i is closed.
    """
    return (2.0 / eps_c_s) * (deviation_m + pred_speed_mps - follower_speed_mps) + pred_accel_mps2


def delay_aware_acceleration(nominal_mps2, stale: np.ndarray, pred_accel_rx_mps2, service_brake):
    """Delay-aware reference (12): while the follower knows its data is stale it cruises (0) if
    the last received predecessor acceleration is >= 0 and service-brakes (-SB_i) if it is < 0;
    otherwise the nominal reference (11)."""
    if not stale.any():  # the common case, kept cheap: this runs every step
        return nominal_mps2
    degraded = np.where(pred_accel_rx_mps2 >= 0.0, 0.0, -service_brake)
    return np.where(stale, degraded, nominal_mps2)


def reference_force(accel_mps2, resistance_n, mass_kg, force_min_n, force_max_n):
    """u_ref = sat(M a* + r, -M B, M T)  [N]   (13): the reference compensates resistance."""
    # minimum/maximum rather than np.clip: several times cheaper on small arrays
    return np.minimum(np.maximum(mass_kg * accel_mps2 + resistance_n, force_min_n), force_max_n)
