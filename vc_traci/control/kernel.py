"""The per-step follower computation compiled into one loop (numba): the same arithmetic as the
numpy reference (:class:`vc_traci.control.follower_step.FollowerStep` with the ``exact`` QP,
:class:`vc_traci.control.speed_limits.SpeedProfile`), operation for operation, so both give the
same numbers (tests hold them equal to 1e-12; on the shipped scenarios the outputs are
identical byte for byte).

Why: at a few followers the numpy step is ~60 calls on arrays of 8 elements, each costing
about a microsecond of call overhead and nothing of arithmetic; the compiled loop does the
whole step in one call. At thousands of followers both are arithmetic-bound and close.

Covered (everything else falls back to numpy, see :func:`supports`): the ``exact`` backend,
``infeasible_braking`` ``full`` or ``emergency``, both formulations, every class-K function.
Per follower j of the batch, in this order:

1. the speed limit: the least of the braking curves to every track limit ahead
   (:meth:`SpeedProfile.allowed_speed`), the vType's maximum and the movement authority's
   braking curve sqrt(2 b (authority - v dt));
2. the controller (:meth:`FollowerController.step`): reference (11)-(13), the HOCBF bounds
   (18)/(21) or the discrete-time bounds, the closed-form QP (22), the infeasible fallback;
3. the Euler step of (1) and the ride record (strongest deceleration, steps beyond SB, jerk);
4. the measurements the recorder needs: the track limit in force (overspeed).

NaN semantics follow numpy's: ``np.minimum``/``np.maximum`` propagate NaN (``_min``/``_max``).
"""

from __future__ import annotations

import math

import numpy as np

try:  # numba is a dependency; without it (or with NUMBA_DISABLE_JIT) the numpy path runs
    from numba import njit
except ImportError:  # pragma: no cover - exercised only where numba is missing
    njit = None

KIND_CODES = {"square": 0, "signed_square": 1, "linear": 2}
FORMULATION_CODES = {"paper": 0, "discrete": 1}
INFEASIBLE_CODES = {"full": 0, "emergency": 1}
SB_TOLERANCE_MPS2 = 1e-6  # = follower_step.SB_TOLERANCE_MPS2 (checked in the tests)
BOUNDARY_TOLERANCE_M = 1e-6  # = discrete_barriers.BOUNDARY_TOLERANCE_M

AVAILABLE = njit is not None


def supports(params) -> bool:
    """Can the compiled step run a controller with these :class:`ControllerParams`?"""
    return (
        AVAILABLE
        and params.backend == "exact"
        and params.infeasible_braking in INFEASIBLE_CODES
        and params.formulation in FORMULATION_CODES
    )


def jit(fn):
    """Compile ``fn`` with numba (cached on disk), or leave it as Python without numba."""
    return njit(cache=True, nogil=True, error_model="numpy")(fn) if AVAILABLE else fn


@jit
def _min(a, b):
    # np.minimum: NaN if either is NaN, else the lesser (the first on ties)
    if a <= b or a != a:
        return a
    return b


@jit
def _max(a, b):
    if a >= b or a != a:
        return a
    return b


@jit
def _alpha(b, kind, gain):
    if kind == 0:
        out = b * b
    elif kind == 1:
        out = b * abs(b)
    else:
        out = b
    return out if gain == 1.0 else gain * out


@jit
def _dalpha(b, kind, gain):
    if kind == 0:
        return 2.0 * gain * b
    if kind == 1:
        return 2.0 * gain * abs(b)
    return gain


@jit
def speed_limits(
    position_m,
    speed_mps,
    starts_m,
    ends_m,
    limits_sq,
    limits_mps,
    curve_decel_mps2,
    max_speed_mps,
    authority_m,
    dt_s,
    out_limit,
    out_track_limit,
):
    """Per follower: the speed limit of the step (into ``out_limit``) and the track limit in
    force at its position (into ``out_track_limit``, for overspeed).

    allowed = min_k sqrt(v_k^2 + 2 b max(s_k - (x + v dt), 0)) over the segments k that have
    not ended, capped by the vType's maximum and, where any authority is finite, by
    sqrt(2 b max(authority - v dt, 0)) (:meth:`SpeedProfile.allowed_speed`, plugin ``step``).
    """
    n, width = starts_m.shape
    any_finite = False
    for j in range(n):
        if math.isfinite(authority_m[j]):
            any_finite = True
            break
    for j in range(n):
        s = position_m[j] + speed_mps[j] * dt_s
        two_b = 2.0 * curve_decel_mps2[j]
        allowed = np.inf
        x = position_m[j]
        idx = -1
        for k in range(width):
            start = starts_m[j, k]
            if start <= x:
                idx += 1
            if ends_m[j, k] > s:
                dist = start - s
                if not dist >= 0.0:  # max(dist, 0): NaN stays NaN in numpy
                    dist = 0.0 if dist == dist else dist
                curve = math.sqrt(limits_sq[j, k] + two_b * dist)
                allowed = _min(allowed, curve)
        limit = _min(allowed, max_speed_mps[j])
        if any_finite:
            room = _max(authority_m[j] - speed_mps[j] * dt_s, 0.0)
            limit = _min(limit, math.sqrt(2.0 * curve_decel_mps2[j] * room))
        out_limit[j] = limit
        out_track_limit[j] = limits_mps[j, idx if idx > 0 else 0]


@jit
def control_step(
    position_m,
    speed_mps,
    rx_position_m,
    rx_speed_mps,
    rx_accel_mps2,
    rx_stale,
    age_s,
    speed_limit_mps,
    has_limit,
    accel_cap_mps2,
    has_cap,
    mass_kg,
    davis_c0,
    davis_c1,
    davis_c2,
    service_brake,
    emergency_brake,
    max_brake,
    force_min_n,
    force_max_n,
    pred_length_m,
    pred_emergency_brake,
    d0_m,
    eps_c_s,
    kind,
    gain,
    formulation,
    infeasible,
    tau_max_s,
    dt_s,
    prev_accel_mps2,
    out,
    ride,
):
    """One control step of every follower (see the module docstring), writing into ``out``:
    rows 0-8 = force, force_ref, feasible (1/0), ub_rbd, ub_standstill, resistance, deviation,
    accel (realised), v_next; ``prev_accel_mps2`` is updated in place (jerk) and ``ride`` =
    [max decel, steps beyond SB, max jerk] too. Returns the number of infeasible followers."""
    n = len(speed_mps)
    discrete = formulation == 1
    # The discrete formulation treats every packet by its age when any packet is old
    # (FollowerController.step: ``if age.any()``).
    aged = False
    if discrete:
        for j in range(n):
            if age_s[j] != 0.0:
                aged = True
                break
    any_valid = False
    min_accel = np.inf
    any_jerk = False
    max_jerk = -np.inf
    eb_steps = 0
    infeasible_steps = 0
    for j in range(n):
        v = speed_mps[j]
        m = mass_kg[j]
        sb = service_brake[j]
        eb_p = pred_emergency_brake[j]
        r = (davis_c0[j] + v * (davis_c1[j] + davis_c2[j] * v)) * m  # (2)
        fmin = force_min_n[j]
        p_pos = rx_position_m[j]
        p_v = rx_speed_mps[j]
        p_a = rx_accel_mps2[j]
        stale = rx_stale[j]
        if discrete:
            fmin = _max(fmin, r - m * emergency_brake[j])
            if aged:
                # worst_case_predecessor(..., extra_steps=0)
                steps = np.rint(age_s[j] / dt_s) + 0.0
                dv = eb_p * dt_s
                k = _min(steps, np.floor(p_v / dv))
                dist = dt_s * (k * p_v - dv * k * (k + 1.0) / 2.0)
                p_pos = p_pos + dist
                p_v = _max(p_v - steps * dv, 0.0)
                stale = age_s[j] > tau_max_s + 0.5 * dt_s
            else:
                stale = False
        fmax = force_max_n[j]
        if has_limit:
            cap = r + m * (speed_limit_mps[j] - v) / dt_s
            floor = _max(fmin, r - m * sb)
            fmax = _min(_max(cap, floor), force_max_n[j])
        gap = p_pos - position_m[j] - pred_length_m[j]  # (4)
        theta = v * v / (2.0 * sb) - p_v * p_v / (2.0 * eb_p)  # (6)
        b1 = gap - theta - d0_m  # (15)
        b2 = gap - d0_m  # (16)
        deviation = _min(b1, b2)  # (14)
        a_ref = (2.0 / eps_c_s) * (deviation + p_v - v) + p_a  # (11)
        if stale:  # (12)
            a_ref = 0.0 if p_a >= 0.0 else -sb
        if has_cap:
            a_ref = _min(a_ref, accel_cap_mps2[j])
        if discrete:
            a_ref = _max(a_ref, -sb)
        force_ref = _min(_max(m * a_ref + r, fmin), fmax)  # (13)
        if discrete:
            v_next_p = _max(p_v - eb_p * dt_s, 0.0)
            free_gap = p_pos + v_next_p * dt_s - position_m[j] - pred_length_m[j]
            k_m = (eb_p - sb) * dt_s / (2.0 * sb)
            pred_braking = v_next_p * v_next_p / (2.0 * eb_p)
            c_m = _min(eb_p * dt_s * dt_s / 2.0, pred_braking)
            c1 = free_gap + pred_braking - d0_m - c_m
            lin = dt_s + k_m
            root = sb * (-lin + math.sqrt(lin * lin + 2.0 * _max(c1, 0.0) / sb))
            v_rbd = root if c1 >= -BOUNDARY_TOLERANCE_M else -np.inf
            c2 = free_gap - d0_m
            v_stand = _max(c2, 0.0) / dt_s if c2 >= -BOUNDARY_TOLERANCE_M else -np.inf
            ub_rbd = r + m * (v_rbd - v) / dt_s if v_rbd >= 0.0 else -np.inf
            ub_stand = r + m * (v_stand - v) / dt_s if v_stand >= 0.0 else -np.inf
        else:
            msb = m * sb
            g = v / msb
            h = (r / msb - 1.0) * v + (p_a / eb_p + 1.0) * p_v + _alpha(b1, kind, gain)
            if g > 1e-12:
                ub_rbd = h / g
            else:
                ub_rbd = np.inf if h >= 0.0 else -np.inf
            rel = p_v - v
            psi1 = rel + _alpha(b2, kind, gain)
            ub_stand = r + m * (p_a + _dalpha(b2, kind, gain) * rel + _alpha(psi1, kind, gain))
        # QP (22), closed form (ExactQP)
        upper = _min(_min(fmax, ub_rbd), ub_stand)
        feasible = upper >= fmin
        force = _max(fmin, _min(force_ref, upper))
        if not feasible:
            force = fmin
            if infeasible == 1:
                force = _max(fmin, r - m * emergency_brake[j])
        if not math.isfinite(force):  # _finite_force
            full = -m * max_brake[j]
            force = fmin if math.isfinite(fmin) else full
            feasible = False
        # (1): dv/dt = (u - r) / M, Euler step as SUMO's
        accel_cmd = (force - r) / m
        v_next = _max(v + accel_cmd * dt_s, 0.0)
        accel = (v_next - v) / dt_s
        out[0, j] = force
        out[1, j] = force_ref
        out[2, j] = 1.0 if feasible else 0.0
        out[3, j] = ub_rbd
        out[4, j] = ub_stand
        out[5, j] = r
        out[6, j] = deviation
        out[7, j] = accel
        out[8, j] = v_next
        if not feasible:
            infeasible_steps += 1
        # RideRecord.update
        if math.isfinite(accel):
            any_valid = True
            min_accel = _min(min_accel, accel)
            if accel < -sb - SB_TOLERANCE_MPS2:
                eb_steps += 1
        else:
            accel = np.nan
        jerk = abs(accel - prev_accel_mps2[j]) / dt_s
        if math.isfinite(jerk):
            any_jerk = True
        if jerk == jerk and not jerk <= max_jerk:
            max_jerk = jerk
        prev_accel_mps2[j] = accel
    if n:
        if any_valid:
            decel = -min_accel
            if decel > ride[0]:
                ride[0] = decel
        ride[1] += eb_steps
        if any_jerk and max_jerk > ride[2]:
            ride[2] = max_jerk
    return infeasible_steps


@jit
def fresh_packets(current, held, position_m, speed_mps, accel_mps2, t_s, max_p, max_v, max_a):
    """Channel fast path: every predecessor's packet of this step, sent now, is plausible
    (:func:`vc_traci.control.channel.plausible`) and delivered at once. Writes the packets
    into ``current`` and, when all are plausible (within the channel's bounds ``max_*``), into
    ``held``; returns whether they were."""
    n = len(position_m)
    ok = True
    for j in range(n):
        p, v, a = position_m[j], speed_mps[j], accel_mps2[j]
        current[0, j] = p
        current[1, j] = v
        current[2, j] = a
        current[3, j] = t_s
        if not (abs(p) <= max_p and v >= 0.0 and v <= max_v and abs(a) <= max_a):
            ok = False
    if ok:
        for j in range(n):
            for i in range(4):
                held[i, j] = current[i, j]
    return ok


@jit
def signal_candidates(
    sig_coord,
    sig_merge,
    sig_pair,
    reach_m,
    position_m,
    pred_position_m,
    coupled,
    chained,
    pred_follower,
    pred_offset_m,
    depth,
    cand,
    passed,
    need,
):
    """First half of the movement authority (plugin ``movement_authority``): the signals that
    could bind each follower this step (``cand``: ahead within its reach, not yet passed by
    its convoy's leader, or a merge signal), which of them the leader has passed (``passed``)
    and the distinct (signal, link) pairs whose state must be read (``need``). Returns -1 when
    no signal is ahead of any follower, else the number of candidates.

    The leader's front in each follower's frame is carried down the chain ``depth`` times:
    head = p_pred (its predecessor) or, where that is a follower too, its head + the frame
    offset (plugin ``_convoy_head``); only a coupled follower counts it."""
    n, width = sig_coord.shape
    any_ahead = False
    for j in range(n):
        for k in range(width):
            rel = sig_coord[j, k] - position_m[j]
            a = rel > 0.0 and rel < reach_m[j]
            cand[j, k] = a
            if a:
                any_ahead = True
    if not any_ahead:
        return -1
    head = pred_position_m.copy()
    new = np.empty(n)
    for _ in range(depth):
        for j in range(n):
            if chained[j]:
                new[j] = head[pred_follower[j]] + pred_offset_m[j]
            else:
                new[j] = pred_position_m[j]
        head[:] = new
    count = 0
    for j in range(n):
        h = head[j] if coupled[j] and math.isfinite(head[j]) else -np.inf
        for k in range(width):
            p = sig_coord[j, k] < h
            passed[j, k] = p
            c = cand[j, k] and (not p or sig_merge[j, k])
            cand[j, k] = c
            if c:
                count += 1
                need[sig_pair[j, k]] = True
    return count


@jit
def signal_authority(
    sig_coord, sig_pair, sig_merge, cand, passed, red, position_m, stop_line_m, out
):
    """Second half: the distance to the first binding red (a candidate that is red and not
    passed) less the stop line, into ``out`` [m]. Returns True, leaving ``out`` alone, when a
    red merge signal behind the leader is contested (the caller asks SUMO for rivals)."""
    n, width = sig_coord.shape
    for j in range(n):
        for k in range(width):
            if cand[j, k] and red[sig_pair[j, k]] and passed[j, k] and sig_merge[j, k]:
                return True
    for j in range(n):
        to_signal = np.inf
        for k in range(width):
            if cand[j, k] and red[sig_pair[j, k]] and not passed[j, k]:
                to_signal = _min(to_signal, sig_coord[j, k] - stop_line_m)
        out[j] = to_signal - position_m[j]
    return False


def warm_up() -> None:
    """Compile (or load from numba's on-disk cache) every kernel of the follower step now, so
    that the first simulation step does not pay for it (a few seconds on a fresh install)."""
    if not AVAILABLE:
        return
    one = np.ones(1)
    flag = np.zeros(1, dtype=np.bool_)
    grid, pairs = np.full((1, 1), np.inf), np.full((1, 1), -1, dtype=np.int64)
    out = np.empty((9, 1))
    control_step(
        one, one, one, one, one, flag, one, one, True, one, True,
        *(one,) * 11, 10.0, 5.0, 0, 1.0, 1, 0, 0.4, 0.1, one.copy(), out, np.zeros(3),
    )  # fmt: skip
    fresh_packets(np.empty((4, 1)), np.empty((4, 1)), one, one, one, 0.0, 1e9, 300.0, 50.0)
    speed_limits(one, one, grid, grid, grid, grid, one, one, one, 0.1, np.empty(1), np.empty(1))
    cand, passed = np.empty((1, 1), dtype=np.bool_), np.empty((1, 1), dtype=np.bool_)
    signal_candidates(
        grid, cand, pairs, one, one, one, flag, flag, np.zeros(1, dtype=np.int64), one, 1,
        cand, passed, np.zeros(2, dtype=np.bool_),
    )  # fmt: skip
    signal_authority(grid, pairs, cand, cand, passed, np.zeros(2, dtype=np.bool_), one, 1.0, one)
