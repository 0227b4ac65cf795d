"""Spacing under the relative braking distance (RBD) principle: (4)-(7)."""

from __future__ import annotations

import numpy as np


def gap(pred_position_m, follower_position_m, pred_length_m):
    """Follower head to predecessor rear, d_i = p_{i-1} - p_i - L_{i-1}  [m]   (4).

    The paper's delay-aware distance d_hat = p_hat_{i-1} - p_i omits L_{i-1}; we keep it (see
    docs/model.md, note 1), so the same function serves true and received predecessor positions.
    """
    return pred_position_m - follower_position_m - pred_length_m


def braking_difference(follower_speed_mps, pred_speed_mps, follower_sb, pred_eb):
    """theta_i = v_i^2 / (2 SB_i) - v_{i-1}^2 / (2 EB_{i-1})  [m]   (6)."""
    v, vp = follower_speed_mps, pred_speed_mps
    return v * v / (2.0 * follower_sb) - vp * vp / (2.0 * pred_eb)


def safe_gap(follower_speed_mps, pred_speed_mps, follower_sb, pred_eb, d0_m):
    """Minimum safe distance d*_i = max(theta_i, 0) + d0  [m]   (5)."""
    theta = braking_difference(follower_speed_mps, pred_speed_mps, follower_sb, pred_eb)
    return np.maximum(theta, 0.0) + d0_m


def spacing_deviation(gap_m, safe_gap_m):
    """delta_i = d_i - d*_i  [m]   (7); the controller drives it to 0, safety needs it >= 0."""
    return gap_m - safe_gap_m
