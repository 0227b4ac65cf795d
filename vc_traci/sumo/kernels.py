"""Compiled per-step loops of the SUMO adapter: the recorder's, the deadlock watch's and the
listener's read checks (numba, see
:mod:`vc_traci.control.kernel`): the same tests as their numpy versions, one call per step
instead of a dozen small-array operations."""

from __future__ import annotations

import numpy as np

from ..control.kernel import AVAILABLE, jit  # noqa: F401 - AVAILABLE for callers

LEAVE, PASS, BEYOND = 1, 2, 4  # event flags per vehicle


@jit
def station_step(
    t_s,
    dt_s,
    position_m,
    speed_mps,
    prev_position_m,
    start_m,
    end_m,
    line_m,
    dwell_since,
    stop_position_m,
    moving_since,
    stopped_mps,
    platform_tolerance_m,
    creep_m,
    flags,
    arrival_s,
    departure_s,
    pass_s,
):
    """Stops and passes of one step (``RunRecorder._stations``), per vehicle i:

    - a stop begins when it is at rest (speed < ``stopped_mps``) with its front on the platform
      of its next station (+- tolerance); it ends, at the time it began to move, once it has
      moved more than ``creep_m`` from where it stood: flag LEAVE, the stop's times in
      ``arrival_s`` and ``departure_s``;
    - its front crossing ``line_m`` (just past the platform's end) is a pass, interpolated in
      time: flag PASS, the time in ``pass_s``;
    - beyond the line it moves on to its next station: flag BEYOND.

    State arrays are updated in place; ``prev_position_m`` becomes ``position_m``. Returns
    the number of vehicles with a flag."""
    n = len(position_m)
    flagged = 0
    for i in range(n):
        f = 0
        pos = position_m[i]
        stopped = speed_mps[i] < stopped_mps
        dwelling = dwell_since[i] == dwell_since[i]
        if stopped or dwelling:
            at_platform = pos >= start_m[i] - platform_tolerance_m and (
                pos <= end_m[i] + platform_tolerance_m
            )
            arrive = stopped and at_platform and not dwelling
            moving = dwelling and not stopped
            if moving and moving_since[i] != moving_since[i]:
                moving_since[i] = t_s
            if dwelling and stopped:
                moving_since[i] = np.nan
            if moving and abs(pos - stop_position_m[i]) > creep_m:
                f |= LEAVE
                arrival_s[i] = dwell_since[i]
                departure_s[i] = moving_since[i]
                dwell_since[i] = np.nan
                moving_since[i] = np.nan
            if arrive:
                dwell_since[i] = t_s
                stop_position_m[i] = pos
        line = line_m[i]
        if pos > line:
            f |= BEYOND
            prev = prev_position_m[i]
            if prev <= line:
                f |= PASS
                dx = pos - prev
                frac = (line - prev) / dx if dx > 0 else 1.0
                pass_s[i] = t_s - dt_s * (1.0 - frac)
        prev_position_m[i] = pos
        flags[i] = f
        if f:
            flagged += 1
    return flagged


@jit
def finite_extreme(values, largest):
    """(the least, or with ``largest`` the greatest, non-NaN value, whether there is one)."""
    best = -np.inf if largest else np.inf
    found = False
    for x in values:
        if x == x:
            found = True
            if (x > best) if largest else (x < best):
                best = x
    return best, found


@jit
def all_within(position_m, anchor_m, tolerance_m):
    """Has no vehicle moved more than ``tolerance_m`` from its anchor (NaN: moved)?"""
    for i in range(len(position_m)):
        if not abs(position_m[i] - anchor_m[i]) <= tolerance_m:
            return False
    return True


def warm_up() -> None:
    """Compile (or load from the on-disk cache) the recorder's kernels now."""
    if not AVAILABLE:
        return
    one = np.ones(1)
    station_step(
        0.0, 0.1, one, one, one.copy(), one, one, one, one.copy(), one.copy(), one.copy(),
        0.1, 1.0, 0.5, np.zeros(1, dtype=np.int8), np.empty(1), np.empty(1), np.empty(1),
    )  # fmt: skip
    finite_extreme(one, True)
    all_within(one, one, 1.0)
    read_checks(one, one, one, one, -1.0)


@jit
def read_checks(speed_mps, odometer_m, route_index, last_route_index, invalid):
    """One pass over a step's reads (``Readings.read``): bit 0 when any speed or
    odometer is SUMO's invalid value (a vehicle in transit; valid values are >= 0), bit 1
    when any route index dropped since the last step (a new route)."""
    flags = 0
    for i in range(len(speed_mps)):
        if speed_mps[i] <= invalid or odometer_m[i] <= invalid:
            flags |= 1
        if route_index[i] < last_route_index[i]:
            flags |= 2
    return flags
