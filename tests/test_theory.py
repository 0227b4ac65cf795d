"""Theoretical minimum headways (vc_traci/studies/theory.py): hand-computed cases and one
comparison with a real SUMO run per signalling mode."""

import math

import numpy as np
import pytest

from vc_traci.config import load_scenario
from vc_traci.outputs import read_table
from vc_traci.studies import theory as th
from vc_traci.studies.capacity import run_in_child, write_saturated_scenario

# A train that accelerates at exactly 1 m/s^2 (383 kN on 383 t, no resistance, unlimited
# power) and brakes at 1 m/s^2.
UNIT = th.RailPhysics(
    mass_t=383.0,
    max_traction_kn=383.0,
    max_power_kw=1e9,
    res_c0_kn=0.0,
    res_c1_kn=0.0,
    res_c2_kn=0.0,
    decel=1.0,
    length_m=50.0,
    min_gap_m=10.0,
    vmax=30.0,
    mass_factor=1.0,
)


def _line(physics=UNIT, signals=(110.0, 600.0), stations=None, depart=100.0, dwell=20.0):
    return th.Line(
        length=1000.0,
        signals=list(signals),
        signal_ids=[f"s{i}" for i in range(len(signals))],
        limits=[(0.0, 1000.0, 30.0)],
        stations=stations or [th.Station("A", 40.0, 100.0, dwell)],
        depart_pos=depart,
        step_s=0.1,
        physics=physics,
    )


def test_rail_physics_is_sumos_rail_model():
    metro = th.RailPhysics(
        383.0, 766.0, 17100.0, 4.50408, 0.29726928, 0.006128, 1.5, 100.0, 10.0, 22.22
    )
    metro = th.RailPhysics(**{**metro.__dict__, "mass_factor": 1.0})
    # the accelerations measured in SUMO 1.28 (sumo_scenarios/metro_line_one_way/README.md)
    assert metro.accel(0.0) == pytest.approx(1.98824, abs=1e-5)
    assert metro.accel(9.92) == pytest.approx(1.978966, abs=1e-5)
    # braking limit decel + R/M: 10 -> 9.84789 m/s in one step
    assert metro.min_next_speed(10.0, 0.1) == pytest.approx(9.84789, abs=1e-5)


def test_euler_stop_curve_stops_within_the_gap():
    for gap in (0.5, 7.0, 123.4, 400.0):
        v = th.safe_stop_speed_euler(gap, 1.5, 0.1, 0.1)
        x, speed = 0.0, v
        x += speed * 0.1
        while speed > 0:
            speed = max(speed - 0.15, 0.0)
            x += speed * 0.1
        assert x <= gap + 1e-9
        assert x > gap - 0.5  # the curve uses the gap, it does not stop far short


def test_platform_capacity_follows_the_fits_rule():
    # metro_line_one_way: 340 m platforms, 100 m trains, 10 m minGap: 345, 235, 125 (15 does
    # not fit)
    assert th.platform_capacity(5.0, 345.0, 100.0, 10.0) == 3
    # a "train" platform: one train long + 10 m
    assert th.platform_capacity(235.0, 345.0, 100.0, 10.0) == 1
    # 60 m trains on 200 m: 200, 130, 60 (-10 does not fit)
    assert th.platform_capacity(0.0, 200.0, 60.0, 10.0) == 3


def test_origin_fixed_block_cycle_by_hand():
    # Inserted at rest at 100 m; the next signal at 110 m; L = 50 m. The next train is
    # inserted once the rear is past 110 m: 60 m at 1 m/s^2 with the Euler update takes
    # n steps with 0.01 n (n + 1) / 2 > 60, n = 110 (11.0 s), after a 20 s dwell.
    line = _line()
    cycle, binding = th.independent_cycle(line, line.stations[0], moving=False)
    assert cycle == pytest.approx(20.0 + 11.0, abs=1e-6)
    assert "insertion" in binding


def test_origin_moving_block_cycle_by_hand():
    # Moving block: the next train is inserted minGap behind the rear: 50 + 20 m, so
    # 0.01 n (n + 1) / 2 > 70, n = 118 (11.8 s).
    line = _line(physics=th.RailPhysics(**{**UNIT.__dict__, "min_gap_m": 20.0}))
    cycle, _ = th.independent_cycle(line, line.stations[0], moving=True)
    assert cycle == pytest.approx(20.0 + 11.8, abs=1e-6)


def test_platform_block_cycle_by_hand():
    # Two blocks: (110, 400] holds the platform (stop point 390 m), the exit signal at 400 m.
    # The follower waits at the home signal (front at 109 m). Cycle = dwell + clearing the
    # platform block from rest (rear past 400 m: 60 m) + the run 109 -> 390 m from rest to
    # rest (a discrete bang-bang profile at 1 m/s^2), all computed step by step here.
    st = th.Station("B", 120.0, 390.0, 30.0)
    line = _line(signals=(0.0, 110.0, 400.0, 900.0), stations=[st], depart=0.0)
    cycle, binding = th.independent_cycle(line, st, moving=False)
    # clearing: 60 m from rest, n = 110 steps, the 110th ending 10.9 s after the first move
    # approach: the Rail model's own curves, integrated independently here
    x, v, t = 109.0, 0.0, 0.0
    while True:
        v_new = min(v + 0.1, th.safe_stop_speed_euler(390.0 - x, 1.0, 0.1, 0.1))
        v_new = max(v_new, v - 0.1)
        x += v_new * 0.1
        t += 0.1
        v = v_new
        if v <= th.HALTING_MPS and 390.0 - x < th.POSITION_EPS:
            break
    # the composition dwell + clearing + approach agrees to within one step (0.1 s)
    assert cycle == pytest.approx(30.0 + 10.9 + t, abs=0.15)
    assert "home signal s1" in binding


@pytest.fixture(scope="module")
def saturated_runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("theory")
    scenario = load_scenario("sumo_scenarios/metro_line_one_way")
    out = {}
    for mode in ("fixed_block", "moving_block"):
        folder = write_saturated_scenario(
            scenario, root / mode / "scenario", mode, 2, duration_s=700.0
        )
        run_in_child(str(folder), str(root / mode), mode)
        out[mode] = (folder, read_table(root / mode, "headways"))
    return out


@pytest.mark.parametrize(("mode", "station"), [("fixed_block", "S02"), ("moving_block", "S01")])
def test_theory_matches_sumo(saturated_runs, mode, station):
    """Fixed block, S02: home signal + clearing + dwell 25 s (64.3 s); moving block, S01:
    insertion minGap behind + dwell 30 s (40.5 s). Measured agreement: within one step."""
    folder, headways = saturated_runs[mode]
    table = th.station_headways(folder, mode, stations=[station])
    theory = float(table["cycle_s"].iloc[0])
    sim = headways[headways.station == station].headway_s.to_numpy()[1:]
    assert len(sim) >= 3
    assert abs(float(np.median(sim)) - theory) <= 0.15
    assert not math.isnan(th.bottleneck(table)["trains_per_h"])
