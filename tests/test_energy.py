"""Energy at the wheel: traction and braking work per step (vc_traci/control/train.py), summed
per train over a real SUMO run (vc_traci/sumo/energy.py) into summary.json."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from vc_traci.cli import main
from vc_traci.control import train
from vc_traci.outputs import read_table


def _unit_train(c0=0.0):
    """1000 kg, resistance c0 M only (N/kg)."""
    return train.TrainArrays.stack(
        [train.TrainParams(mass_kg=1000.0, length_m=10.0, davis_c0=c0, davis_c1=0.0, davis_c2=0.0)]
    )


def test_work_of_a_hand_computed_profile():
    """1000 kg, dt = 1 s: 0 -> 10 m/s at 1 m/s^2, 5 s at 10 m/s, 10 -> 0 at 1 m/s^2.
    Without resistance: u = +1000 N while accelerating, each step's distance v' dt:
    traction 1000 (1 + 2 + ... + 10) = 55 kJ; cruising needs no force; braking u = -1000 N
    over 9 + 8 + ... + 0 m: 45 kJ. With c0 = 0.1 N/kg (100 N): accelerating u = 1100 N,
    traction 60.5 kJ, cruising 100 N x 10 m x 5 = 5 kJ more; braking u = -900 N, 40.5 kJ."""
    v = np.array([0.0] + list(range(1, 11)) + [10.0] * 5 + list(range(9, -1, -1)), float)
    for c0, traction_j, braking_j in ((0.0, 55e3, 45e3), (0.1, 65.5e3, 40.5e3)):
        t = b = 0.0
        for v0, v1 in zip(v[:-1], v[1:], strict=True):
            dt, db = train.step_work(np.array([v0]), np.array([v1]), 1.0, _unit_train(c0))
            t, b = t + float(dt[0]), b + float(db[0])
        assert t == pytest.approx(traction_j, rel=1e-12)
        assert b == pytest.approx(braking_j, rel=1e-12)
    # a train that was not there the step before does no work
    dt, db = train.step_work(np.array([np.nan]), np.array([5.0]), 1.0, _unit_train())
    assert dt[0] == 0.0 and db[0] == 0.0


def test_run_energy_is_every_trains_step_work(metro_copy, tmp_path):
    """On SUMO (metro_line_one_way, 350 s, every step sampled): summary.json's energy is the
    step work of every train's sampled speeds, summed (followers and SUMO's leaders alike);
    the net is traction less regen_efficiency x braking; train-km is the distance run, each
    step at its new speed (the run ends with every train running at 17-22 m/s, so a distance
    taken at the old speed would differ)."""
    toml = metro_copy / "vc.toml"
    toml.write_text(
        "regen_efficiency = 0.6\n"
        + re.sub(
            r"(?m)^trajectory_every_s.*$",
            "trajectory_every_s = 0.1\nend_s = 350.0",
            toml.read_text(),
        )
    )
    out = tmp_path / "out"
    assert main(["run", str(metro_copy), "--out", str(out), "--no-progress", "--no-plots"]) == 0
    energy = json.loads((out / "summary.json").read_text())["energy"]
    traj = read_table(out, "trajectory").sort_values(["train", "time"])
    params = train.TrainParams(mass_kg=383000.0, length_m=100.0)
    arrays = train.TrainArrays.stack([params])
    traction = braking = km = 0.0
    assert (traj.groupby("train")["speed"].last() > 10.0).all()
    for _, g in traj.groupby("train"):
        v = g["speed"].to_numpy(float)
        t, b = train.step_work(v[:-1], v[1:], 0.1, arrays)
        traction, braking = traction + t.sum() / 3.6e6, braking + b.sum() / 3.6e6
        km += (v[1:] * 0.1).sum() / 1000.0
        assert energy["trains"][g["train"].iloc[0]]["km"] == pytest.approx(
            (v[1:] * 0.1).sum() / 1000.0, rel=1e-6, abs=1e-6
        )
    assert traction > 100.0 and braking > 10.0
    assert energy["traction_kwh"] == pytest.approx(traction, rel=1e-6)
    assert energy["braking_kwh"] == pytest.approx(braking, rel=1e-6)
    assert energy["train_km"] == pytest.approx(km, rel=1e-6)
    assert energy["net_kwh"] == pytest.approx(traction - 0.6 * braking, rel=1e-6)
    assert energy["net_kwh_per_train_km"] == pytest.approx(energy["net_kwh"] / km, rel=1e-9)


def test_regen_efficiency_is_checked(metro_copy, capsys):
    toml = metro_copy / "vc.toml"
    toml.write_text("regen_efficiency = 1.5\n" + toml.read_text())
    assert main(["run", str(metro_copy), "--out", str(metro_copy / "o"), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert "regen_efficiency" in err and err.count("\n") == 1
