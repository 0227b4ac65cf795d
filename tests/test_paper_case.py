"""The paper's case study (Section IV), measured."""

import numpy as np
import pytest

from vc_traci.control.controller import ControllerParams
from vc_traci.studies.paper import run_case, summarize


@pytest.fixture(scope="module")
def nominal():
    return summarize(run_case("nominal", ControllerParams()))


@pytest.fixture(scope="module")
def delay():
    return summarize(run_case("delay", ControllerParams()))


def test_nominal_converges_to_d0_with_small_deviation(nominal):
    for f in nominal["followers"].values():
        assert abs(f["final_gap"] - 10.0) <= 0.5
        assert f["max_margin"] <= 15.0
        assert f["infeasible_steps"] == 0
        # Literal discretisation of the continuous-time HOCBF: a small violation (docs/safety.md).
        assert -1.0 < f["min_margin"] < 0.0


def test_delay_case_gap_peaks_near_300_m(delay):
    assert 250.0 <= delay["followers"]["1"]["max_gap"] <= 350.0
    assert delay["followers"]["2"]["max_gap"] < 100.0


def test_backends_give_the_same_trajectory():
    a = run_case("delay", ControllerParams(backend="exact"), duration_s=130.0)
    b = run_case("delay", ControllerParams(backend="osqp"), duration_s=130.0)
    np.testing.assert_allclose(b.columns["position"], a.columns["position"], atol=1e-6)
    np.testing.assert_array_equal(b.columns["delayed"], a.columns["delayed"])
