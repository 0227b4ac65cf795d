"""One step of every VC follower: T2T link, control, integration (Algorithm, lines 4-7 and 10).

The standalone simulator and the SUMO plugin both call :meth:`FollowerStep.step`, so the two
paths cannot drift: given the same follower states and predecessor packets they command the
same speeds, bit for bit. Pure numpy, no SUMO.

Per step k (time t):
1. every predecessor sends Psi_{i-1}(t) = [p, v, a] on its link (an implausible packet, e.g. a
   NaN or SUMO's invalid value of a vehicle in transit, is lost);
2. each follower receives through its T2T FIFO (9) and knows the age t - s of what it holds;
3. :class:`FollowerController` computes u (reference (11)-(13), barriers, QP (22));
4. the semi-implicit Euler step of (1): v' = max(v + (u - r(v)) dt / M, 0).

It also keeps the ride-quality record of the followers: strongest deceleration, follower-steps
braking beyond service braking SB, and the largest jerk.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import kernel, train
from .channel import Received, T2TChannel
from .controller import ControlOutput, FollowerController

# Braking beyond SB by less than this is rounding (u = r - M SB gives -SB +- 1e-13 m/s^2).
SB_TOLERANCE_MPS2 = 1e-6


class StepResult(NamedTuple):
    rx: Received  # what each follower holds from its predecessor
    out: ControlOutput  # forces and what led to them
    accel_mps2: np.ndarray  # realised acceleration of the step (v' - v) / dt [m/s^2]
    speed_next_mps: np.ndarray  # v' to command [m/s] (NaN where the follower's state is invalid)


class RideRecord:
    """Ride quality over a run, for followers whose order may change (membership)."""

    def __init__(self) -> None:
        # [strongest deceleration [m/s^2], follower-steps beyond SB, largest jerk [m/s^3]]: one
        # array, so that the compiled step updates it in place.
        self.state = np.zeros(3)
        self._prev_accel = np.zeros(0)

    @property
    def max_decel_mps2(self) -> float:
        return float(self.state[0])

    @property
    def eb_steps(self) -> int:  # follower-steps braking beyond the follower's SB
        return int(self.state[1])

    @property
    def max_jerk_mps3(self) -> float:
        return float(self.state[2])

    def resize(self, keep: np.ndarray, n_new: int) -> None:
        self._prev_accel = np.concatenate([self._prev_accel[keep], np.full(n_new, np.nan)])

    def update(self, accel_mps2: np.ndarray, service_brake: np.ndarray, dt_s: float) -> None:
        valid = np.isfinite(accel_mps2)
        if not valid.all():
            accel_mps2 = np.where(valid, accel_mps2, np.nan)
        if len(accel_mps2):
            decel = -np.nanmin(accel_mps2) if valid.any() else 0.0
            self.state[0] = max(self.max_decel_mps2, float(decel))
            self.state[1] += int(np.count_nonzero(accel_mps2 < -service_brake - SB_TOLERANCE_MPS2))
            jerk = np.abs(accel_mps2 - self._prev_accel) / dt_s
            if np.isfinite(jerk).any():
                self.state[2] = max(self.max_jerk_mps3, float(np.nanmax(jerk)))
        self._prev_accel = accel_mps2


class FollowerStep:
    """Channel + controller + Euler integration for a batch of followers (links in order).

    ``compiled`` (default: where :func:`vc_traci.control.kernel.supports` the controller) runs
    the step as one compiled loop; ``False`` runs the numpy reference. Both give the same
    numbers.
    """

    def __init__(
        self, controller: FollowerController, channel: T2TChannel, compiled: bool | None = None
    ):
        self.controller = controller
        self.channel = channel
        self.dt_s = channel.dt_s
        self.ride = RideRecord()
        self.ride.resize(np.arange(0), channel.n_links)
        self.infeasible_steps = 0
        self._static = None
        supported = kernel.supports(controller.params)
        self.compiled = supported if compiled is None else bool(compiled) and supported

    def resize(self, keep: np.ndarray, n_new: int) -> None:
        """Keep the followers ``keep`` (in that order) and append ``n_new`` new ones."""
        keep = np.asarray(keep, dtype=int)
        self.channel.resize(keep, n_new)
        self.ride.resize(keep, n_new)

    def step(
        self,
        t_s: float,
        position_m,
        speed_mps,
        pred_position_m,
        pred_speed_mps,
        pred_accel_mps2,
        speed_limit_mps=None,
        accel_cap_mps2=None,
    ) -> StepResult:
        """Send the predecessors' packets, receive, control and integrate one step."""
        dt = self.dt_s
        if self.compiled and np.ndim(speed_mps) == 1 and np.ndim(position_m) == 1:
            return self._step_compiled(
                t_s,
                position_m,
                speed_mps,
                pred_position_m,
                pred_speed_mps,
                pred_accel_mps2,
                speed_limit_mps,
                accel_cap_mps2,
            )
        self.channel.send(t_s, pred_position_m, pred_speed_mps, pred_accel_mps2)
        rx = self.channel.receive(t_s)
        out = self.controller.step(
            position_m,
            speed_mps,
            rx.position_m,
            rx.speed_mps,
            rx.accel_mps2,
            rx.stale,
            speed_limit_mps=speed_limit_mps,
            dt_s=dt,
            accel_cap_mps2=accel_cap_mps2,
            age_s=t_s - rx.sent_s,
        )
        accel_cmd = train.acceleration(out.force_n, speed_mps, self.controller.followers)
        v_next = train.next_speed(speed_mps, accel_cmd, dt)  # (1), SUMO's Euler update
        accel = (v_next - speed_mps) / dt
        self.ride.update(accel, self.controller.followers.service_brake, dt)
        self.infeasible_steps += int(np.count_nonzero(~out.feasible))
        return StepResult(rx, out, accel, v_next)

    def _step_compiled(
        self,
        t_s,
        position_m,
        speed_mps,
        pred_position_m,
        pred_speed_mps,
        pred_accel_mps2,
        speed_limit_mps,
        accel_cap_mps2,
    ) -> StepResult:
        """:meth:`step` through :func:`vc_traci.control.kernel.control_step`."""
        # (The controller's arrays and parameters are the same from step to step: packed once.)
        rx = self.channel.send_receive(t_s, pred_position_m, pred_speed_mps, pred_accel_mps2)
        n = len(rx.position_m)
        out = np.empty((9, n))
        empty = _EMPTY if n else np.zeros(0)
        limit = empty if speed_limit_mps is None else _per_follower(speed_limit_mps, n)
        cap = empty if accel_cap_mps2 is None else _per_follower(accel_cap_mps2, n)
        self.infeasible_steps += kernel.control_step(
            np.asarray(position_m, dtype=float),
            np.asarray(speed_mps, dtype=float),
            rx.position_m,
            rx.speed_mps,
            rx.accel_mps2,
            rx.stale,
            t_s - rx.sent_s,
            limit,
            speed_limit_mps is not None,
            cap,
            accel_cap_mps2 is not None,
            *self._static_args(),
            self.ride._prev_accel,
            out,
            self.ride.state,
        )
        force, force_ref, feasible, ub_rbd, ub_stand, r, deviation, accel, v_next = out
        result = ControlOutput(force, force_ref, feasible != 0.0, ub_rbd, ub_stand, r, deviation)
        return StepResult(rx, result, accel, v_next)

    def _static_args(self) -> tuple:
        """The kernel's follower parameters and controller settings, packed once per batch."""
        ctrl = self.controller
        key = ctrl.version
        if self._static is None or self._static[0] != key:
            p = ctrl.params
            args = (
                *kernel_follower_arrays(ctrl),
                float(p.d0_m),
                float(p.eps_c_s),
                kernel.KIND_CODES[p.class_k.kind],
                float(p.class_k.gain),
                kernel.FORMULATION_CODES[p.formulation],
                kernel.INFEASIBLE_CODES[p.infeasible_braking],
                float(p.tau_max_s),
                float(self.dt_s),
            )
            self._static = (key, args)
        return self._static[1]


def kernel_follower_arrays(ctrl: FollowerController) -> tuple:
    """The per-follower arrays :func:`vc_traci.control.kernel.control_step` takes, in its
    order: mass, Davis C0-C2, SB, EB, B, the force limits (3), the predecessor's length and
    EB."""
    f = ctrl.followers
    return (
        f.mass_kg,
        f.davis_c0,
        f.davis_c1,
        f.davis_c2,
        f.service_brake,
        f.emergency_brake,
        f.max_brake,
        ctrl.force_min_n,
        ctrl.force_max_n,
        ctrl.pred_length_m,
        ctrl.pred_emergency_brake,
    )


_EMPTY = np.zeros(1)  # placeholder for an absent per-follower input (never read)


def _per_follower(values, n: int) -> np.ndarray:
    """``values`` as a float array of one entry per follower (a scalar applies to all)."""
    values = np.asarray(values, dtype=float)
    return np.full(n, float(values)) if values.ndim == 0 else values
