"""Train-to-train (T2T) radio: one FIFO of timestamped packets per predecessor->follower link.

A packet is the predecessor's state Psi_{i-1}(s) = [p, v, a] stamped with its send time s.
A delay model gives each packet its delivery time; the follower holds the freshest packet
(largest send time) delivered so far. It decides that its data is stale from the timestamp
alone: ``age = t - s > stale_after_s``. Nothing else tells it.

All links live in arrays (a ring buffer of ``capacity`` packets per link), so sending and
receiving for every follower is one numpy operation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ..errors import ConfigError
from . import kernel

_TIME_EPS = 1e-9  # s; steps are k * dt in floating point


@dataclass(frozen=True)
class DelayEpisode:
    """One delay episode (9) on one link: from t' = ``start_s`` packets are delayed by ``tau_s``
    until the communication module clears the delay at t'' = ``end_s``.

    Received state: Psi(t') on [t', t'+tau), Psi(t - tau) on [t'+tau, t''), Psi(t) from t''.
    Equivalently a packet sent at s in (t', t'') is delivered at min(s + tau, t'').
    """

    link: int
    start_s: float
    tau_s: float
    end_s: float

    def __post_init__(self) -> None:
        for name in ("start_s", "tau_s", "end_s"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ConfigError(name, f"must be a finite number, got {value!r}")
        if not isinstance(self.link, (int, np.integer)) or self.link < 0:
            raise ConfigError("link", f"must be a link index >= 0, got {self.link!r}")
        if self.tau_s < 0:
            raise ConfigError("tau_s", f"must be >= 0, got {self.tau_s!r}")
        if self.end_s <= self.start_s + self.tau_s:
            # (9) assumes t'' > t' + tau.
            raise ConfigError(
                "end_s", f"must be > start_s + tau_s = {self.start_s + self.tau_s} (t'' > t' + tau)"
            )


class DelayEpisodes:
    """Delay model made of any number of :class:`DelayEpisode` (overlaps take the larger delay)."""

    def __init__(self, episodes=()):
        self.episodes = tuple(episodes)
        self._link = np.array([e.link for e in self.episodes], dtype=int)
        self._start = np.array([e.start_s for e in self.episodes], dtype=float)
        self._tau = np.array([e.tau_s for e in self.episodes], dtype=float)
        self._end = np.array([e.end_s for e in self.episodes], dtype=float)
        self._window = (self._start.min(), self._end.max()) if len(self.episodes) else (0.0, -1.0)

    @property
    def max_delay_s(self) -> float:
        return float(self._tau.max()) if len(self.episodes) else 0.0

    def may_delay(self, send_s: float) -> bool:
        """False when no episode can delay a packet sent at ``send_s`` (a cheap test)."""
        return self._window[0] < send_s < self._window[1]

    def delivery_time(self, send_s: float, n_links: int) -> np.ndarray:
        """Delivery time of the packet every link sends at ``send_s``."""
        deliver = np.full(n_links, float(send_s))
        if self._window[0] < send_s < self._window[1]:
            active = (send_s > self._start + _TIME_EPS) & (send_s < self._end - _TIME_EPS)
            active &= self._link < n_links
            if active.any():
                late = np.minimum(send_s + self._tau[active], self._end[active])
                np.maximum.at(deliver, self._link[active], late)
        return deliver


class RandomDelays:
    """Every packet delayed by a random time uniform in [0, ``tau_max_s``], and lost with
    probability ``loss_probability`` (never delivered); reproducible from ``seed``."""

    def __init__(
        self,
        tau_max_s: float,
        loss_probability: float = 0.0,
        seed: int = 0,
        dt_s: float | None = None,
    ):
        if not (0.0 <= tau_max_s < math.inf):
            raise ConfigError("tau_max_s", f"must be a finite number >= 0, got {tau_max_s!r}")
        if not (0.0 <= loss_probability < 1.0):
            raise ConfigError("loss_probability", f"must be in [0, 1), got {loss_probability!r}")
        self.tau_max_s = float(tau_max_s)
        self.loss_probability = float(loss_probability)
        self._rng = np.random.default_rng(seed)

    @property
    def max_delay_s(self) -> float:
        return self.tau_max_s

    def may_delay(self, send_s: float) -> bool:
        return self.tau_max_s > 0.0 or self.loss_probability > 0.0

    def delivery_time(self, send_s: float, n_links: int) -> np.ndarray:
        deliver = send_s + self._rng.uniform(0.0, self.tau_max_s, n_links)
        if self.loss_probability:
            deliver[self._rng.random(n_links) < self.loss_probability] = np.inf
        return deliver


class CombinedDelays:
    """Several delay models at once: a packet arrives when the latest of them lets it."""

    def __init__(self, models):
        self.models = tuple(models)

    @property
    def max_delay_s(self) -> float:
        return max((m.max_delay_s for m in self.models), default=0.0)

    def may_delay(self, send_s: float) -> bool:
        return any(m.may_delay(send_s) for m in self.models)

    def delivery_time(self, send_s: float, n_links: int) -> np.ndarray:
        deliver = np.full(n_links, float(send_s))
        for m in self.models:
            if m.may_delay(send_s):
                deliver = np.maximum(deliver, m.delivery_time(send_s, n_links))
        return deliver


class Received(NamedTuple):
    """What each follower holds from its predecessor (arrays over links)."""

    position_m: np.ndarray
    speed_mps: np.ndarray
    accel_mps2: np.ndarray
    sent_s: np.ndarray
    stale: np.ndarray  # the follower's own decision from the timestamps


# A packet is plausible for a train only within these bounds; anything else (NaN, inf, SUMO's
# invalid value -1073741824 of a vehicle in transit, a corrupted frame) is a lost packet.
MAX_PLAUSIBLE_SPEED_MPS = 300.0
MAX_PLAUSIBLE_ACCEL_MPS2 = 50.0
MAX_PLAUSIBLE_POSITION_M = 1e9
# In-flight packets are kept in a ring of at most this many send steps. Delays longer than
# that many steps are thinned (only every m-th packet is queued, the others count as lost),
# so memory never grows with tau / dt; the follower still knows every packet's exact age.
MAX_RING_ROWS = 512


def plausible(position_m, speed_mps, accel_mps2) -> np.ndarray:
    """True where a packet (p, v, a) can be a train's state; NaN/inf/huge values are not."""
    with np.errstate(invalid="ignore"):
        return (
            (np.abs(position_m) <= MAX_PLAUSIBLE_POSITION_M)
            & (speed_mps >= 0.0)
            & (speed_mps <= MAX_PLAUSIBLE_SPEED_MPS)
            & (np.abs(accel_mps2) <= MAX_PLAUSIBLE_ACCEL_MPS2)
        )


def _no_packets(*shape: int) -> np.ndarray:
    """Packet slots (p, v, a, sent) holding nothing: NaN states, sent at -inf."""
    slots = np.full((4, *shape), np.nan)
    slots[3] = -np.inf
    return slots


class T2TChannel:
    """Batched FIFO channels for ``n_links`` predecessor->follower links.

    Each step the predecessors send one packet per link; a packet due now is taken directly,
    a late one waits in a ring of rows (one row per queued send step). An implausible packet
    (see :func:`plausible`) is never delivered: to the follower it is a lost packet.
    """

    def __init__(
        self,
        n_links: int,
        dt_s: float,
        delays: DelayEpisodes | None = None,
        stale_after_s: float | None = None,
    ):
        if not (dt_s > 0 and math.isfinite(dt_s)):
            raise ConfigError("step_length_s", f"must be a finite number > 0, got {dt_s!r}")
        self.dt_s = float(dt_s)
        self.delays = delays if delays is not None else DelayEpisodes()
        # A fresh packet is sent at this very step (age 0); anything older than half a step is
        # stale. Larger thresholds tolerate nominal latency.
        self.stale_after_s = 0.5 * dt_s if stale_after_s is None else float(stale_after_s)
        self.n_links = 0
        self._set_capacity()
        self._buf = _no_packets(self.capacity, 0)  # p, v, a, sent of queued packets
        self._deliver = np.full((self.capacity, 0), np.inf)
        self._sends = 0  # send steps so far (thinning counter)
        self._head = 0  # next ring row
        self._in_flight_until = -np.inf  # latest delivery time of a queued packet
        self._current = _no_packets(0)  # this step's packets
        self._current_due = np.zeros(0, dtype=bool)  # ... delivered at once
        self._all_due = False
        self._held = _no_packets(0)  # the freshest packet each follower holds
        self._handshake = np.zeros(0, dtype=bool)  # links whose first packet is still to come
        self._any_handshake = False
        self._fresh_due = self._not_stale = np.zeros(0, dtype=bool)
        self.resize(np.arange(0), n_links)

    def _set_capacity(self) -> None:
        max_delay = self.delays.max_delay_s
        need = math.floor(max_delay / self.dt_s + _TIME_EPS) + 2 if math.isfinite(max_delay) else 0
        self.capacity = int(min(max(need, 2), MAX_RING_ROWS))
        # Queue every ``thin``-th send step, so that capacity * thin steps cover the delay.
        self.thin = max(1, math.ceil(need / MAX_RING_ROWS))

    def set_delays(self, delays) -> None:
        """Replace the delay model (queued packets keep their delivery times)."""
        old = self.capacity
        self.delays = delays
        self._set_capacity()
        if self.capacity != old:
            buf = _no_packets(self.capacity, self.n_links)
            deliver = np.full((self.capacity, self.n_links), np.inf)
            keep = min(old, self.capacity)
            rows = [(self._head - 1 - i) % old for i in range(keep)][::-1]
            buf[:, :keep] = self._buf[:, rows]
            deliver[:keep] = self._deliver[rows]
            self._buf, self._deliver, self._head = buf, deliver, keep % self.capacity

    def resize(self, keep: np.ndarray, n_new: int) -> None:
        """Keep the links ``keep`` (in that order) and append ``n_new`` empty ones."""
        keep = np.asarray(keep, dtype=int)
        self._buf = np.concatenate([self._buf[:, :, keep], _no_packets(self.capacity, n_new)], 2)
        self._deliver = np.concatenate(
            [self._deliver[:, keep], np.full((self.capacity, n_new), np.inf)], axis=1
        )
        self._held = np.concatenate([self._held[:, keep], _no_packets(n_new)], axis=1)
        self._current = np.concatenate([self._current[:, keep], _no_packets(n_new)], axis=1)
        self._current_due = np.concatenate([self._current_due[keep], np.zeros(n_new, bool)])
        self._all_due = False  # the new links have no packet of this step
        self.n_links = len(keep) + n_new
        # A new link opens with a handshake (the coupling exchanges the two trains' states):
        # its first packet arrives at once, whatever the delay model does to the later ones.
        # Without it, a train coupled while packets run late would hold nothing, and brake
        # as for a lost link, until the first late packet arrived.
        self._handshake = np.concatenate([self._handshake[keep], np.ones(n_new, dtype=bool)])
        self._any_handshake = bool(n_new) or bool(self._handshake.any())

    def send(self, t_s: float, position_m, speed_mps, accel_mps2) -> None:
        """Every predecessor sends its state at time ``t_s`` on its link."""
        packet = self._current
        packet[0] = position_m
        packet[1] = speed_mps
        packet[2] = accel_mps2
        packet[3] = t_s
        ok = plausible(packet[0], packet[1], packet[2])
        if self.delays.may_delay(t_s):
            deliver = self.delays.delivery_time(t_s, self.n_links)
        else:
            deliver = None
        if self._any_handshake:
            if deliver is not None:
                deliver = np.where(self._handshake, float(t_s), deliver)
            self._handshake[:] = False
            self._any_handshake = False
        if ok.all() and deliver is None:
            self._current_due = np.ones(self.n_links, dtype=bool)
            self._all_due = True
            return
        if deliver is None:
            deliver = np.full(self.n_links, float(t_s))
        deliver = np.where(ok, deliver, np.inf)  # an implausible packet is lost
        due = deliver <= t_s + _TIME_EPS
        self._current_due = due
        self._all_due = bool(due.all())
        late = ~due & np.isfinite(deliver)
        self._sends += 1
        if late.any() and self._sends % self.thin == 0:
            row = self._head
            self._head = (self._head + 1) % self.capacity
            self._buf[:, row] = packet
            self._deliver[row] = np.where(late, deliver, np.inf)
            self._in_flight_until = max(self._in_flight_until, float(deliver[late].max()))

    def send_receive(self, t_s: float, position_m, speed_mps, accel_mps2) -> Received:
        """:meth:`send` then :meth:`receive`; with the compiled kernel, the common step (no
        delay can apply now and every packet is plausible: each follower takes this step's
        packet, whatever is still queued, as ``send`` + ``receive`` do) in one call."""
        position_m = np.asarray(position_m, dtype=float)
        speed_mps = np.asarray(speed_mps, dtype=float)
        accel_mps2 = np.asarray(accel_mps2, dtype=float)
        if (
            kernel.AVAILABLE
            and position_m.ndim == speed_mps.ndim == accel_mps2.ndim == 1
            and len(position_m) == len(speed_mps) == len(accel_mps2) == self.n_links
            and not self.delays.may_delay(t_s)
            and kernel.fresh_packets(
                self._current,
                self._held,
                position_m,
                speed_mps,
                accel_mps2,
                float(t_s),
                MAX_PLAUSIBLE_POSITION_M,
                MAX_PLAUSIBLE_SPEED_MPS,
                MAX_PLAUSIBLE_ACCEL_MPS2,
            )
        ):
            return self.took_fresh()
        self.send(t_s, position_m, speed_mps, accel_mps2)
        return self.receive(t_s)

    def fresh_buffers(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(current packets, held packets, all-False stale flags) for a caller that runs
        ``kernel.fresh_packets`` itself (the fused step), then ``took_fresh``."""
        if len(self._not_stale) != self.n_links:
            self._fresh_due = np.ones(self.n_links, dtype=bool)
            self._not_stale = np.zeros(self.n_links, dtype=bool)
        return self._current, self._held, self._not_stale

    def took_fresh(self, held: np.ndarray | None = None) -> Received:
        """After ``kernel.fresh_packets`` held every link's packet of this step: the state
        ``send`` + ``receive`` leave on that path (all due, the held packets are this step's)
        and what each follower holds (``held``: a copy of them made already)."""
        self._all_due = True
        if self._any_handshake:  # every link's packet of this step arrived: handshakes done
            self._handshake[:] = False
            self._any_handshake = False
        self.fresh_buffers()  # (the due and stale flags sized to the links)
        self._current_due = self._fresh_due
        if held is None:
            held = self._held.copy()
        return Received(held[0], held[1], held[2], held[3], self._not_stale.copy())

    def receive(self, t_s: float) -> Received:
        """Deliver every packet due by ``t_s``; each follower keeps the freshest one."""
        held = self._held
        if self._all_due:
            # Every link's packet of this step arrived: it is the freshest there can be (a
            # queued packet is older), so nothing else need be looked at.
            held[:] = self._current
            p, v, a, sent = held.copy()
            return Received(p, v, a, sent, np.zeros(self.n_links, dtype=bool))
        if self._in_flight_until > -np.inf:
            due = self._deliver <= t_s + _TIME_EPS
            if due.any():
                sent = np.where(due, self._buf[3], -np.inf)
                row = np.argmax(sent, axis=0)
                cols = np.arange(self.n_links)
                best_sent = sent[row, cols]
                newer = best_sent > held[3]
                if newer.any():
                    held[:, newer] = self._buf[:, row[newer], cols[newer]]
                self._deliver[due] = np.inf  # delivered: never again
                if not np.isfinite(self._deliver).any():
                    self._in_flight_until = -np.inf  # nothing queued any more
        now = self._current_due & (self._current[3] > held[3])
        if now.any():
            held[:, now] = self._current[:, now]
        stale = (t_s - held[3]) > self.stale_after_s
        return Received(held[0].copy(), held[1].copy(), held[2].copy(), held[3].copy(), stale)
