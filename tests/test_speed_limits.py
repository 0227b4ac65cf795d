import numpy as np
import pytest

from vc_traci.control.speed_limits import SpeedProfile

# One route: 22 m/s from 0, 16 m/s from 1000 m, 22 m/s again from 1500 m.
PROFILE = SpeedProfile(np.array([[0.0, 1000.0, 1500.0]]), np.array([[22.0, 16.0, 22.0]]))


@pytest.mark.parametrize(
    "s, expected",
    [
        (0.0, 22.0),  # far from the lower limit
        (900.0, np.sqrt(16.0**2 + 2 * 1.5 * 100.0)),  # braking curve to 16 m/s at 1000 m
        (990.0, np.sqrt(16.0**2 + 2 * 1.5 * 10.0)),
        (1200.0, 16.0),  # inside the lower limit
        (1600.0, 22.0),  # past it
    ],
)
def test_allowed_speed_hand_values(s, expected):
    got = PROFILE.allowed_speed(np.array([s]), np.array([1.5]))
    assert got[0] == pytest.approx(min(expected, 22.0))


def test_vectorised_over_followers_and_padding():
    p = SpeedProfile(np.array([[0.0, 1000.0], [0.0, np.inf]]), np.array([[22.0, 10.0], [15.0, 0]]))
    got = p.allowed_speed(np.array([1000.0 - 50.0, 5000.0]), np.array([1.0, 1.0]), ahead_m=0.0)
    np.testing.assert_allclose(got, [np.sqrt(100.0 + 100.0), 15.0])


def test_limit_at():
    got = [PROFILE.limit_at(np.array([s]))[0] for s in (0.0, 999.0, 1000.0, 1700.0)]
    assert got == [22.0, 22.0, 16.0, 22.0]
