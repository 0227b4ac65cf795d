"""The columns of the trajectory tables both simulators write (SI units), in one place."""

from __future__ import annotations

# time [s], train id, position along the route [m], speed [m/s], acceleration [m/s^2],
# force u and reference u_ref [N], true gap d (4) and safe gap d* (5) [m], what the follower
# received (p, v, a of its predecessor), its stale-data decision, QP feasibility.
TRAJECTORY_COLUMNS = [
    "time",
    "train",
    "position",
    "speed",
    "acceleration",
    "force",
    "force_ref",
    "gap",
    "safe_gap",
    "pred_position_rx",
    "pred_speed_rx",
    "pred_accel_rx",
    "delayed",
    "feasible",
]
# SUMO runs add the edge and the position on it [m].
SUMO_TRAJECTORY_COLUMNS = TRAJECTORY_COLUMNS + ["edge", "lane_pos"]
