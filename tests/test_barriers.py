import numpy as np
import pytest

from vc_traci.control import barriers
from vc_traci.control.barriers import ClassK
from vc_traci.errors import ConfigError

M, SB, EB = 383_000.0, 1.5, 1.8
R10 = 8089.5728  # Davis resistance at 10 m/s [N]


def paper_18(u, v, r, vp, ap, b1):
    """(18) literally as printed in the paper (alpha = b^2)."""
    return -(v / (M * SB)) * u + (r / (M * SB) - 1) * v + (ap / EB + 1) * vp + b1**2


def paper_21(u, v, r, vp, ap, b2):
    """(21) literally as printed in the paper (alpha = b^2)."""
    return -u / M + r / M + ap + 2 * (vp - v) * b2 + (vp - v + b2**2) ** 2


def test_barrier_candidates_eq15_16():
    assert barriers.barrier_b1(50.0, 22.0, 10.0) == 18.0
    assert barriers.barrier_b2(50.0, 10.0) == 40.0


def test_rbd_bound_eq18_hand_value():
    # ub = r - M SB + (a/EB + 1) vp M SB / v + b1^2 M SB / v
    #    = 8089.5728 - 574500 + 497900 + 229800
    ub, g, h = barriers.rbd_barrier_bound(2.0, 10.0, R10, M, SB, 12.0, -0.5, EB, ClassK())
    assert ub == pytest.approx(161289.5728, rel=1e-12)
    assert paper_18(ub, 10.0, R10, 12.0, -0.5, 2.0) == pytest.approx(0.0, abs=1e-12)
    assert paper_18(ub - 1.0, 10.0, R10, 12.0, -0.5, 2.0) > 0
    assert paper_18(ub + 1.0, 10.0, R10, 12.0, -0.5, 2.0) < 0


def test_rbd_bound_at_standstill_has_no_u_term():
    ub, _, _ = barriers.rbd_barrier_bound(
        np.array([1.0, -1.0]), 0.0, 4504.08, M, SB, 0.0, 0.0, EB, ClassK("signed_square")
    )
    assert ub[0] == np.inf  # holds for every u
    assert ub[1] == -np.inf  # fails for every u: infeasible


def test_standstill_bound_eq21_hand_value():
    # r + M (a + 2 b2 (vp - v) + (vp - v + b2^2)^2) = 8089.5728 + 383000 * 132.5
    ub = barriers.standstill_barrier_bound(3.0, 10.0, R10, M, 12.0, -0.5, ClassK())
    assert ub == pytest.approx(50755589.5728, rel=1e-12)
    assert paper_21(ub, 10.0, R10, 12.0, -0.5, 3.0) == pytest.approx(0.0, abs=1e-9)


def test_class_k_choices():
    b = np.array([-2.0, 0.0, 3.0])
    np.testing.assert_array_equal(ClassK().alpha(b), [4.0, 0.0, 9.0])
    np.testing.assert_array_equal(ClassK("signed_square").alpha(b), [-4.0, 0.0, 9.0])
    np.testing.assert_array_equal(ClassK("linear", 0.5).alpha(b), [-1.0, 0.0, 1.5])
    np.testing.assert_array_equal(ClassK("signed_square").dalpha(b), [4.0, 0.0, 6.0])
    with pytest.raises(ConfigError, match="class_k"):
        ClassK("cubic")
    with pytest.raises(ConfigError, match="class_k_gain"):
        ClassK("linear", -1.0)
