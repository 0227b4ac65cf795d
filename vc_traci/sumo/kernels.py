"""Compiled per-step loops of the SUMO adapter: the recorder's, the deadlock watch's and the
listener's read checks (numba, see
:mod:`vc_traci.control.kernel`): the same tests as their numpy versions, one call per step
instead of a dozen small-array operations."""

from __future__ import annotations

import numpy as np

from ..control.kernel import (  # noqa: F401 - AVAILABLE for callers
    AVAILABLE,
    _min,
    control_step,
    fresh_packets,
    jit,
    signal_authority,
    signal_candidates,
    speed_limits,
)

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


def extreme(values: np.ndarray, largest: bool):
    """(min or max over the non-NaN values, whether there is one)."""
    if AVAILABLE:
        return finite_extreme(np.asarray(values, dtype=float), largest)
    if not values.size or np.isnan(values).all():
        return 0.0, False
    return (np.nanmax(values) if largest else np.nanmin(values)), True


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
    read_checks(one, one, one, one, -1.0, one, 0.1, 1e-6)
    _warm_up_fused()


def _warm_up_fused() -> None:
    one, flag, rows = np.ones(1), np.zeros(1, dtype=np.bool_), np.zeros(1, dtype=np.int64)
    grid, grid_b = np.full((1, 1), np.inf), np.zeros((1, 1), dtype=np.bool_)
    pairs = np.zeros((1, 1), dtype=np.int64)
    block = np.zeros((BLOCK_ROWS, 1))
    follower_inputs(
        one, one, one, True, rows, rows, one, True, one, 0.1, block, True, grid, grid_b,
        pairs, one, flag, flag, rows, 1, grid_b.copy(), grid_b.copy(), np.zeros(2, np.bool_),
    )  # fmt: skip
    follower_control(
        0.0, block, 0, grid, pairs, grid_b, grid_b, grid_b, flag, 1.0, flag, flag, one, 1.0,
        one, True, True, one, 1.0, 1.0, grid, grid, grid, grid, one, one, 0.1, np.zeros((4, 1)),
        np.zeros((4, 1)), 1e9, 300.0, 50.0, one, True, np.ones((11, 1)), np.ones(5), 0, 0, 0,
        one.copy(), np.zeros(3), flag, one.copy(), flag, True, rows.copy(), np.zeros(4),
    )  # fmt: skip


@jit
def read_checks(
    speed_mps, odometer_m, route_index, last_route_index, invalid, last_odometer_m, dt_s, tol_m
):
    """One pass over a step's reads (``Readings.read``): bit 0 when any speed or
    odometer is SUMO's invalid value (a vehicle in transit; valid values are >= 0), bit 1
    when any route index dropped since the last step (a new route), bit 2 when an odometer
    moved by more than ``tol_m`` other than speed * ``dt_s`` since ``last_odometer_m`` (one
    step ago, in these rows; empty: not checked)."""
    flags = 0
    moves = len(last_odometer_m) == len(speed_mps)
    for i in range(len(speed_mps)):
        if speed_mps[i] <= invalid or odometer_m[i] <= invalid:
            flags |= 1
        if route_index[i] < last_route_index[i]:
            flags |= 2
        if moves and abs(odometer_m[i] - last_odometer_m[i] - speed_mps[i] * dt_s) > tol_m:
            flags |= 4
    return flags


# --- the fused follower step (``vc_traci.sumo.fused``) ------------------------------------
# Rows of its per-step block of floats (one block a step: what it returns are views of it).
F_POS, F_V, P_POS, P_V, P_A, AUTHORITY, LIMIT, TRACK_LIMIT, AGE, RX, OUT = (
    0,
    1,
    2,
    3,
    4,
    5,
    6,
    7,
    8,
    9,
    13,
)
BLOCK_ROWS = OUT + 9  # RX: the four rows each follower holds; ``control_step``'s nine last
FUSED_OK, FUSED_CONTESTED, FUSED_IMPLAUSIBLE = 0, 1, 2


@jit
def follower_inputs(
    position_m,
    speed_mps,
    speed_prev_mps,
    has_prev,
    f_rows,
    p_rows,
    p_offset_m,
    offset_any,
    sent_mps,
    dt_s,
    block,
    has_pairs,
    sig_coord,
    sig_merge,
    sig_pair,
    reach_m,
    coupled,
    chained,
    pred_follower,
    depth,
    cand,
    passed,
    need,
):
    """First half of the fused step: the followers' and their predecessors' states into
    ``block`` (rows F_POS .. P_A, as ``Readings.predecessor_state`` with every predecessor on
    the network: the acceleration (v - v_before) / dt, NaN where last step's speed is
    unknown), the followers moved by a command not the listener's (as
    ``_override_foreign_commands``), and the signal candidates (``signal_candidates``).
    Returns (foreign commands, unknown accelerations, candidates; -1: no signal ahead)."""
    n = len(f_rows)
    foreign = 0
    unknown = 0
    for j in range(n):
        f = f_rows[j]
        r = p_rows[j]
        v = speed_mps[f]
        block[F_POS, j] = position_m[f]
        block[F_V, j] = v
        block[P_POS, j] = position_m[r] + p_offset_m[j] if offset_any else position_m[r]
        vp = speed_mps[r]
        block[P_V, j] = vp
        a = (vp - speed_prev_mps[r]) / dt_s if has_prev else np.nan
        if a != a:
            unknown += 1
        block[P_A, j] = a
        s = sent_mps[j]
        if v != s and s == s and v == v:
            foreign += 1
    count = -1
    if has_pairs:
        count = signal_candidates(
            sig_coord,
            sig_merge,
            sig_pair,
            reach_m,
            block[F_POS],
            block[P_POS],
            coupled,
            chained,
            pred_follower,
            p_offset_m,
            depth,
            cand,
            passed,
            need,
        )
    return foreign, unknown, count


@jit
def follower_control(
    t_s,
    block,
    count,
    sig_coord,
    sig_pair,
    sig_merge,
    cand,
    passed,
    red,
    stop_line_m,
    other,
    coupled,
    gap_m,
    d0_m,
    junction_m,
    has_junction,
    any_release,
    release_at_m,
    opening_zone_m,
    follow_margin_m,
    starts_m,
    ends_m,
    limits_sq,
    limits_mps,
    curve_decel_mps2,
    max_speed_mps,
    dt_s,
    current,
    held,
    max_p,
    max_v,
    max_a,
    accel_cap_mps2,
    has_cap,
    static_f,
    static_c,
    kind,
    formulation,
    infeasible,
    prev_accel_mps2,
    ride,
    not_stale,
    sent_mps,
    resend,
    has_resend,
    changed,
    extremes,
):
    """Second half: the movement authority (``Authority.movement_authority``), the speed
    limit (``speed_limits``), the channel's fresh packets (``fresh_packets``), the control
    step (``control_step``) and the changed commands (``_command``: the followers whose new
    speed differs from the one sent, or must be sent again, and is a number; ``sent_mps``
    updated), and what the recorder takes of them (``extremes``: the least RBD margin, 1 if
    any, the greatest overspeed, 1 if any, as ``finite_extreme`` of the listener's
    ``rbd_margins`` and ``overspeed_mps``). Returns (code, infeasible followers, changed
    commands): FUSED_CONTESTED (a red
    merge signal behind a leader) and FUSED_IMPLAUSIBLE (a packet the channel must drop)
    return before anything outside ``block`` changed, for the general path to take over."""
    n = block.shape[1]
    f_pos, f_v, auth = block[F_POS], block[F_V], block[AUTHORITY]
    for j in range(n):
        auth[j] = np.inf
    if count > 0:
        if signal_authority(
            sig_coord, sig_pair, sig_merge, cand, passed, red, f_pos, stop_line_m, auth
        ):
            return FUSED_CONTESTED, 0, 0
    for j in range(n):
        if other[j]:
            auth[j] = _min(auth[j], gap_m[j] - d0_m)
    if has_junction:
        for j in range(n):
            auth[j] = _min(auth[j], junction_m[j])
    if any_release:
        for j in range(n):
            if coupled[j] and f_pos[j] >= release_at_m[j] - opening_zone_m:
                auth[j] = _min(auth[j], gap_m[j] - follow_margin_m - stop_line_m)
    speed_limits(
        f_pos,
        f_v,
        starts_m,
        ends_m,
        limits_sq,
        limits_mps,
        curve_decel_mps2,
        max_speed_mps,
        auth,
        dt_s,
        block[LIMIT],
        block[TRACK_LIMIT],
    )
    if not fresh_packets(
        current, held, block[P_POS], block[P_V], block[P_A], t_s, max_p, max_v, max_a
    ):
        return FUSED_IMPLAUSIBLE, 0, 0
    age = block[AGE]
    for j in range(n):
        age[j] = t_s - held[3, j]
        for i in range(4):
            block[RX + i, j] = held[i, j]
    out = block[OUT:]
    infeasible_steps = control_step(
        f_pos,
        f_v,
        held[0],
        held[1],
        held[2],
        not_stale,
        age,
        block[LIMIT],
        True,
        accel_cap_mps2,
        has_cap,
        static_f[0],
        static_f[1],
        static_f[2],
        static_f[3],
        static_f[4],
        static_f[5],
        static_f[6],
        static_f[7],
        static_f[8],
        static_f[9],
        static_f[10],
        static_c[0],
        static_c[1],
        kind,
        static_c[2],
        formulation,
        infeasible,
        static_c[3],
        static_c[4],
        prev_accel_mps2,
        out,
        ride,
    )
    low, high = np.inf, -np.inf
    any_low = any_high = False
    deviation, track = out[6], block[TRACK_LIMIT]
    for j in range(n):
        d = deviation[j]
        if d == d:
            any_low = True
            if d < low:
                low = d
        over = f_v[j] - track[j]
        if over == over:
            any_high = True
            if over > high:
                high = over
    extremes[0], extremes[1], extremes[2], extremes[3] = low, any_low, high, any_high
    v_next = out[8]
    n_changed = 0
    for j in range(n):
        v = v_next[j]
        if (v != sent_mps[j] or (has_resend and resend[j])) and v == v:
            changed[n_changed] = j
            n_changed += 1
            sent_mps[j] = v
    return FUSED_OK, infeasible_steps, n_changed
