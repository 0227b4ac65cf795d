import numpy as np
import pytest

from vc_traci.control.channel import DelayEpisode, DelayEpisodes, T2TChannel
from vc_traci.errors import ConfigError

DT = 0.02
T1, TAU, T2 = 1.0, 0.3, 2.0  # t', tau, t''


def run_channel(episodes, n_links=2, until=3.0):
    """Send p = send time on every link each step; return {step: Received}."""
    ch = T2TChannel(n_links, DT, DelayEpisodes(episodes))
    out = {}
    for k in range(int(round(until / DT)) + 1):
        t = k * DT
        ch.send(t, np.full(n_links, t), np.full(n_links, 2 * t), np.full(n_links, -t))
        out[k] = ch.receive(t)
    return out


def test_three_regimes_of_eq9():
    out = run_channel([DelayEpisode(link=0, start_s=T1, tau_s=TAU, end_s=T2)])
    for k, rx in out.items():
        t = k * DT
        if T1 <= t < T1 + TAU - 1e-9:
            expected = T1  # Psi(t'): nothing arrives, the packet of t' is held
        elif T1 + TAU - 1e-9 <= t < T2 - 1e-9:
            expected = t - TAU  # Psi(t - tau)
        else:
            expected = t  # Psi(t)
        assert rx.sent_s[0] == pytest.approx(expected, abs=1e-9), t
        assert rx.position_m[0] == pytest.approx(expected, abs=1e-9)
        assert rx.speed_mps[0] == pytest.approx(2 * expected, abs=1e-9)
        assert rx.accel_mps2[0] == pytest.approx(-expected, abs=1e-9)
        # The follower's own decision from timestamps: stale iff the packet is old.
        assert bool(rx.stale[0]) == (T1 + 1e-9 < t < T2 - 1e-9), t
        # The other link is unaffected.
        assert rx.sent_s[1] == pytest.approx(t) and not rx.stale[1]


def test_any_number_of_episodes_per_run():
    eps = [
        DelayEpisode(0, 0.5, 0.1, 0.8),
        DelayEpisode(0, 1.5, 0.2, 2.0),
        DelayEpisode(1, 1.0, 0.4, 1.6),
    ]
    out = run_channel(eps)
    assert out[int(round(0.7 / DT))].sent_s[0] == pytest.approx(0.6)
    assert out[int(round(1.9 / DT))].sent_s[0] == pytest.approx(1.7)
    assert out[int(round(1.5 / DT))].sent_s[1] == pytest.approx(1.1)
    assert not out[int(round(2.5 / DT))].stale.any()


def test_resize_keeps_link_state():
    ch = T2TChannel(3, DT)
    ch.send(0.0, np.array([1.0, 2.0, 3.0]), np.zeros(3), np.zeros(3))
    ch.receive(0.0)
    ch.resize(np.array([2, 0]), 1)
    rx = ch.receive(0.02)
    np.testing.assert_array_equal(rx.position_m[:2], [3.0, 1.0])
    assert np.isnan(rx.position_m[2]) and rx.stale.all()  # no packet yet on the new link


@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"end_s": 1.2}, "end_s"),
        ({"tau_s": -0.1}, "tau_s"),
        ({"link": -1}, "link"),
        ({"start_s": float("inf")}, "start_s"),
    ],
)
def test_episode_validation(kwargs, field):
    base = {"link": 0, "start_s": 1.0, "tau_s": 0.4, "end_s": 3.0} | kwargs
    with pytest.raises(ConfigError) as err:
        DelayEpisode(**base)
    assert err.value.field == field


def test_implausible_packets_are_lost_and_the_last_good_one_is_held():
    """NaN, inf, SUMO's invalid value (-1073741824) and huge values are lost packets: the
    follower keeps its last good packet and sees its age grow (stale)."""
    ch = T2TChannel(4, DT)
    ch.send(0.0, np.full(4, 5.0), np.full(4, 10.0), np.zeros(4))
    ch.receive(0.0)
    bad_p = np.array([np.nan, 6.0, -1073741824.0, 6.0])
    bad_v = np.array([11.0, np.inf, -1073741824.0, 1e6])
    ch.send(DT, bad_p, bad_v, np.zeros(4))
    rx = ch.receive(DT)
    np.testing.assert_array_equal(rx.position_m, np.full(4, 5.0))
    np.testing.assert_array_equal(rx.sent_s, np.zeros(4))
    assert rx.stale.all()
    ch.send(2 * DT, np.full(4, 7.0), np.array([12.0, 12.0, 12.0, np.nan]), np.zeros(4))
    rx = ch.receive(2 * DT)
    np.testing.assert_array_equal(rx.position_m, [7.0, 7.0, 7.0, 5.0])
    np.testing.assert_array_equal(rx.stale, [False, False, False, True])


def test_delay_buffer_does_not_grow_with_tau():
    """tau = 1e7 s at dt = 0.02 would need 5e8 ring rows; the ring stays bounded and the
    (thinned) packets still arrive tau late, with their exact age."""
    from vc_traci.control.channel import MAX_RING_ROWS

    ch = T2TChannel(2, DT, DelayEpisodes([DelayEpisode(0, 0.0, 1e7, 2e7)]))
    assert ch.capacity <= MAX_RING_ROWS
    assert ch._buf.nbytes <= 4 * MAX_RING_ROWS * 2 * 8
    # A moderate long delay (20 s = 1000 steps > ring): packets arrive thinned but on time.
    ch = T2TChannel(1, DT, DelayEpisodes([DelayEpisode(0, 1.0, 20.0, 60.0)]))
    assert ch.capacity <= MAX_RING_ROWS and ch.thin == 2
    ages = []
    for k in range(int(round(40.0 / DT)) + 1):
        t = k * DT
        ch.send(t, np.array([t]), np.array([1.0]), np.zeros(1))
        rx = ch.receive(t)
        ages.append(t - rx.sent_s[0])
    ages = np.array(ages)
    times = np.arange(len(ages)) * DT
    during = (times > 21.0 + 1e-9) & (times < 40.0)
    # Psi(t - tau) up to the thinning: age in [tau, tau + thin * dt].
    assert (ages[during] >= 20.0 - 1e-9).all() and (ages[during] <= 20.0 + 2 * DT + 1e-9).all()
    assert ages[times < 1.0 - 1e-9].max() == 0.0
