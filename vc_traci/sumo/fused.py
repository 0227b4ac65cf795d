"""The fused follower step: the listener's control section in two compiled calls.

In the common step (every predecessor on the network and read, no delay that can apply now,
compiled controller) the section from "whose speed did someone else command" to "which
commands changed" runs as :func:`.kernels.follower_inputs`, one read of the signals it
names, and :func:`.kernels.follower_control`, instead of some forty small array operations
and six kernel dispatches. It computes what the general path (``VirtualCouplingListener``'s
``_control``) computes, operation for operation: the outputs are identical byte for byte
(``tools/outputs_digest.py``), and the general path takes over, from what is computed
already, where the common case does not hold (a contested merge signal, an implausible
packet).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..control import channel as t2t
from ..control import kernel
from ..control.controller import ControlOutput
from ..control.follower_step import kernel_follower_arrays
from . import kernels as rk
from .authority import OPENING_ZONE_M
from .rail_rules import STOP_LINE_M, SUMO_RAIL_FOLLOW_MARGIN_M

_NONE_F = np.zeros(1)  # an absent per-follower float input (never read)
_NONE_B = np.zeros(1, dtype=bool)
_NONE_2D = np.zeros((1, 1))
_NONE_2D_B = np.zeros((1, 1), dtype=bool)
_NONE_2D_I = np.zeros((1, 1), dtype=np.int64)


class FusedStep:
    """The fused control section of one listener (see the module docstring)."""

    def __init__(self, vc):
        self.vc = vc
        self._static: _Table | None = None
        self.steps = 0  # steps that ran fused to the end (tests, benchmarks)
        # Steps handed to the general path half-way: a contested merge signal, an
        # implausible packet.
        self.handed_back = {"contested_signal": 0, "implausible_packet": 0}
        # The recorder's figures of the step (``VirtualCouplingListener.step_extremes``).
        self._extremes = np.zeros(4)
        self.extremes: tuple | None = None
        self.extremes_time_s = -np.inf

    def applies(self) -> bool:
        """Can this step run fused? (Else the general path runs it.)"""
        vc = self.vc
        fleet, channel = vc.fleet, vc.channel
        return (
            vc.compiled
            and rk.AVAILABLE
            and not vc.io.subscribes
            and not vc._resend_every_step
            and fleet.all_real
            and not vc.readings._any_invalid
            and channel.n_links == len(fleet.followers)
            and not channel.delays.may_delay(vc.time_s)
        )

    def run(self) -> None:
        """The control section of this step, fused where it can be."""
        vc = self.vc
        fleet, readings, authority, paths = vc.fleet, vc.readings, vc.authority, vc.paths
        n = len(fleet.followers)
        table = self._table()
        block = np.empty((rk.BLOCK_ROWS, n))
        other, coupled, gap = authority.leaders()
        if table.has_pairs:
            need = np.zeros(len(authority._sig_pairs) + 1, dtype=bool)
        else:
            need = _NONE_B
        prev = readings.speed_prev
        foreign, unknown, count = rk.follower_inputs(
            readings.position,
            readings.speed,
            _NONE_F if prev is None else prev,
            prev is not None,
            fleet.f_rows,
            fleet.p_rows,
            paths.p_offset,
            paths.offset_any,
            fleet.sent_mps,
            vc.dt_s,
            block,
            table.has_pairs,
            *table.inputs,
            coupled,
            *table.chain,
            *table.work,
            need,
        )
        if foreign:
            vc._override_foreign_commands()
        f_pos, f_v = block[rk.F_POS], block[rk.F_V]
        p_a = block[rk.P_A]
        if unknown:  # last step's speed unknown (a vehicle that just came): SUMO's value
            rows = np.flatnonzero(p_a != p_a)
            p_rows = fleet.p_rows[rows]
            p_a[rows] = vc.io.accel([fleet.ids[r] for r in p_rows.tolist()], p_rows)
        red = authority.signal_red_pairs(np.flatnonzero(need[:-1])) if count > 0 else _NONE_B
        junction = authority.junction_authority(f_pos, f_v)
        stops = vc.plans.stops
        cap = None if stops is None else stops.update(vc.time_s, f_pos, f_v)
        resend = None
        if vc._resend:
            resend = np.fromiter((f in vc._resend for f in fleet.followers), bool, n)
        ch, ride = vc.channel, vc.follower_step.ride
        changed = np.empty(n, dtype=np.int64)
        current, held, not_stale = ch.fresh_buffers()
        code, infeasible, n_changed = rk.follower_control(
            vc.time_s,
            block,
            count,
            *table.signals,
            *table.work,
            red,
            STOP_LINE_M,
            other,
            coupled,
            gap,
            table.d0_m,
            _NONE_F if junction is None else junction,
            junction is not None,
            paths.any_release,
            paths.release_at,
            OPENING_ZONE_M,
            SUMO_RAIL_FOLLOW_MARGIN_M,
            *table.limits,
            vc.dt_s,
            current,
            held,
            t2t.MAX_PLAUSIBLE_POSITION_M,
            t2t.MAX_PLAUSIBLE_SPEED_MPS,
            t2t.MAX_PLAUSIBLE_ACCEL_MPS2,
            _NONE_F if cap is None else cap,
            cap is not None,
            *table.control,
            ride._prev_accel,
            ride.state,
            not_stale,
            fleet.sent_mps,
            _NONE_B if resend is None else resend,
            resend is not None,
            changed,
            self._extremes,
        )
        if code != rk.FUSED_OK:  # the general path, from what is computed already
            reason = "contested_signal" if code == rk.FUSED_CONTESTED else "implausible_packet"
            self.handed_back[reason] += 1
            vc._control(f_pos, f_v, block[rk.P_POS], block[rk.P_V], p_a, cap)
            return
        self.steps += 1
        low, any_low, high, any_high = self._extremes.tolist()
        self.extremes = (low, any_low != 0.0, high, any_high != 0.0)
        self.extremes_time_s = vc.time_s
        vc._resend.clear()
        authority.track_limit = block[rk.TRACK_LIMIT]
        out = block[rk.OUT :]
        v_next = out[8]
        if n_changed:
            changed = changed[:n_changed]
            set_speed, fol = vc.io.set_speed, fleet.followers
            for j, speed in zip(changed.tolist(), v_next[changed].tolist(), strict=True):
                set_speed(fol[j], speed)
        vc.follower_step.infeasible_steps += infeasible
        vc.last_command_mps = v_next
        vc.follower_steps += n
        vc.last_rx = ch.took_fresh(block[rk.RX : rk.RX + 4])
        vc.last_output = ControlOutput(
            out[0], out[1], out[2] != 0.0, out[3], out[4], out[5], out[6]
        )

    def _table(self) -> _Table:
        """The kernels' inputs that change only with the follower table (or the controller)."""
        vc = self.vc
        key = (vc.fleet.membership_version, vc.controller.version)
        if self._static is None or self._static.key != key:
            self._static = _Table.of(vc, key)
        return self._static


class _Table(NamedTuple):
    """Arguments of the fused kernels, packed once per follower table."""

    key: tuple
    has_pairs: bool
    inputs: tuple  # sig_coord, sig_merge, sig_pair, reach (follower_inputs' order)
    signals: tuple  # sig_coord, sig_pair, sig_merge (follower_control's order)
    chain: tuple  # chained, pred_follower, chain depth
    work: tuple  # candidate and passed masks, reused from step to step
    limits: tuple  # the speed profile, curve deceleration, vType maximum speed
    control: tuple  # per-follower floats, controller scalars, kind, formulation, infeasible
    d0_m: float

    @classmethod
    def of(cls, vc, key) -> _Table:
        authority, fleet, ctrl = vc.authority, vc.fleet, vc.controller
        has_pairs = bool(authority._sig_pairs)
        if has_pairs:
            coord, merge, pair = authority.sig_coord, authority.sig_merge, authority.sig_pair
            reach = authority._signal_reach
            work = (np.empty(coord.shape, dtype=bool), np.empty(coord.shape, dtype=bool))
        else:
            coord, merge, pair, reach = _NONE_2D, _NONE_2D_B, _NONE_2D_I, _NONE_F
            work = (_NONE_2D_B, _NONE_2D_B)
        p = ctrl.params
        per_follower = kernel_follower_arrays(ctrl)
        n = len(fleet.followers)
        static_f = np.empty((len(per_follower), n))
        for i, values in enumerate(per_follower):
            static_f[i] = values
        static_c = np.array([p.d0_m, p.eps_c_s, p.class_k.gain, p.tau_max_s, vc.dt_s], dtype=float)
        return cls(
            key,
            has_pairs,
            (coord, merge, pair, reach),
            (coord, pair, merge),
            (fleet.chained, fleet.pred_follower, fleet.chain_depth),
            work,
            (*authority.speed_profile_arrays(), fleet.follower_max_speed),
            (
                static_f,
                static_c,
                kernel.KIND_CODES[p.class_k.kind],
                kernel.FORMULATION_CODES[p.formulation],
                kernel.INFEASIBLE_CODES[p.infeasible_braking],
            ),
            float(vc.scenario.controller.d0_m),
        )
