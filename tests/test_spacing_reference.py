import numpy as np
import pytest

from vc_traci.control import reference, spacing


def test_gap_eq4_subtracts_predecessor_length():
    assert spacing.gap(500.0, 380.0, 100.0) == 20.0


def test_braking_difference_eq6_paper_values():
    # Paper, after (7): 50 m/s -> 138 m, 20 m/s -> 22 m with SB = 1.5, EB = 1.8.
    assert spacing.braking_difference(50.0, 50.0, 1.5, 1.8) == pytest.approx(138.888888, abs=1e-5)
    assert spacing.braking_difference(20.0, 20.0, 1.5, 1.8) == pytest.approx(22.222222, abs=1e-5)


def test_safe_gap_eq5_clips_negative_theta():
    assert spacing.safe_gap(20.0, 20.0, 1.5, 1.8, 10.0) == pytest.approx(32.222222, abs=1e-5)
    # follower slower: theta < 0 -> d0
    assert spacing.safe_gap(5.0, 20.0, 1.5, 1.8, 10.0) == 10.0
    assert spacing.spacing_deviation(40.0, 32.0) == 8.0


def test_reference_acceleration_eq11():
    # 2/5 * 5 + 2/5 * (20 - 18) + 0.1
    assert reference.reference_acceleration(5.0, 20.0, 18.0, 0.1, 5.0) == pytest.approx(2.9)


def test_delay_aware_switch_eq12():
    nominal = np.array([2.9, 2.9, 2.9, 2.9])
    stale = np.array([False, True, True, False])
    a_rx = np.array([0.3, 0.0, -0.1, -0.1])
    out = reference.delay_aware_acceleration(nominal, stale, a_rx, 1.5)
    np.testing.assert_array_equal(out, [2.9, 0.0, -1.5, 2.9])


def test_reference_force_eq13_saturates():
    m = 383_000.0
    r = 4504.08
    got = reference.reference_force(np.array([0.5, 3.0, -3.0]), r, m, -2 * m, 2 * m)
    np.testing.assert_allclose(got, [0.5 * m + r, 2 * m, -2 * m])
