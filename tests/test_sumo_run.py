"""The run command on the metro_line_one_way scenario (shortened), VC and --no-vc, with real
libsumo."""

import json
import re
import shutil
from pathlib import Path

import pytest

from vc_traci.cli import main
from vc_traci.outputs import read_table

ROOT = Path(__file__).resolve().parents[1]


def shorten(folder, end_s):
    toml = folder / "vc.toml"
    toml.write_text(
        re.sub(
            r"(?m)^trajectory_every_s.*$",
            f"trajectory_every_s = 1.0\nend_s = {end_s}",
            toml.read_text(),
        )
    )


def test_vc_run_outputs(metro_copy, tmp_path, capsys):
    shorten(metro_copy, 700.0)
    out = tmp_path / "out"
    assert main(["run", str(metro_copy), "--out", str(out), "--no-progress"]) == 0
    table = capsys.readouterr().out
    assert "S01" in table and "collisions 0" in table
    summary = json.loads((out / "summary.json").read_text())
    assert summary["collisions"] == 0
    assert summary["min_rbd_margin_m"] >= -1.0
    assert summary["followers"] == 24
    assert summary["sim_s"] >= 700.0 - 1e-6
    for key in ("max_follower_decel_mps2", "follower_eb_steps", "max_follower_jerk_mps3"):
        assert key in summary
    stations = {s["station"] for s in summary["stations"]}
    assert {"S01", "S02", "S03"} <= stations
    traj = read_table(out, "trajectory")
    for col in (
        "time",
        "train",
        "position",
        "speed",
        "gap",
        "safe_gap",
        "pred_position_rx",
        "delayed",
        "feasible",
        "edge",
        "lane_pos",
    ):
        assert col in traj.columns
    followers = traj[traj.train.str.endswith((".1", ".2"))]
    assert followers["force_ref"].notna().all()
    st = read_table(out, "stations")
    assert list(st.columns) == ["station", "train", "convoy", "arrival", "departure", "dwell"]
    # Followers dwell because their predecessor dwells: every train of c00 stops at S02.
    s02 = st[(st.station == "S02") & (st.convoy == "c00")]
    assert set(s02.train) == {"c00.0", "c00.1", "c00.2"}
    assert (s02.dwell > 10).all()
    hw = read_table(out, "headways")
    assert list(hw.columns) == ["station", "train", "predecessor", "headway_s", "kind"]
    assert (hw.headway_s > 0).all()
    assert (out / "sumo" / "stops.xml").exists() and (out / "sumo" / "collisions.xml").exists()


def test_no_vc_baseline_leaves_every_train_to_sumo(metro_copy, tmp_path, capsys):
    shorten(metro_copy, 400.0)
    out = tmp_path / "base"
    assert main(["run", str(metro_copy), "--out", str(out), "--no-vc", "--no-progress"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    # One name per mode, compare's: SUMO alone on this line's signals is fixed block.
    assert summary["mode"] == summary["signalling"] == "fixed_block"
    assert summary["followers"] == 0
    assert summary["collisions"] == 0 and summary["infeasible_steps"] == 0
    printed = capsys.readouterr().out
    assert "mode fixed_block: SUMO drives every train (no followers), collisions 0" in printed
    assert "None" not in printed and " - " not in printed, printed
    hw = read_table(out, "headways")
    # Fixed block: followers of one convoy are a block apart, far more than under VC.
    s02 = hw[hw.station == "S02"]
    assert s02.headway_s.min() > 30.0


def test_mode_names_the_block_system_sumo_runs(metro_copy, tmp_path, capsys):
    """--no-vc under SUMO's moving block is "moving_block" (compare's name); a VC run names the
    block system between its convoys; the console has a number or "none" everywhere."""
    shorten(metro_copy, 150.0)
    moving = ["--sumo-args", "--railsignal-moving-block true", "--no-progress", "--no-plots"]
    out = tmp_path / "mb"
    assert main(["run", str(metro_copy), "--out", str(out), "--no-vc", *moving]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["mode"] == summary["signalling"] == "moving_block"
    out = tmp_path / "vc"
    assert main(["run", str(metro_copy), "--out", str(out), *moving]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert (summary["mode"], summary["signalling"]) == ("virtual_coupling", "moving_block")
    printed = capsys.readouterr().out
    assert "mode virtual_coupling over moving_block: followers 24, min RBD margin " in printed
    assert "None" not in printed and " - " not in printed, printed


def test_heterogeneous_convoy_in_sumo(metro_copy, tmp_path):
    """Different lengths, masses and braking rates within one convoy, per vType."""
    rou = metro_copy / "metro.rou.xml"
    text = rou.read_text()
    vtype = re.search(r'<vType id="metro"[^>]*/>', text).group(0)
    short = vtype.replace('id="metro"', 'id="metro_short"').replace('length="100"', 'length="80"')
    long_ = vtype.replace('id="metro"', 'id="metro_long"').replace('length="100"', 'length="120"')
    text = text.replace(vtype, "\n    ".join([vtype, short, long_]))
    for c in range(12):
        text = text.replace(
            f'<vehicle id="c{c:02d}.1" type="metro"', f'<vehicle id="c{c:02d}.1" type="metro_short"'
        )
        text = re.sub(
            rf'<vehicle id="c{c:02d}\.2" type="metro"( route="line" depart="[^"]*") '
            r'departPos="[^"]*"',
            rf'<vehicle id="c{c:02d}.2" type="metro_long"\1 departPos="240"',
            text,
        )
    assert text.count('type="metro_long"') == 12 and text.count('type="metro_short"') == 12
    rou.write_text(text)
    toml = metro_copy / "vc.toml"
    toml.write_text(
        toml.read_text().replace(
            "[convoys]",
            """[trains.metro_short]
length_m = 80.0
mass_kg = 300000.0
service_brake = 1.2
emergency_brake = 1.6
[trains.metro_long]
length_m = 120.0
mass_kg = 450000.0
service_brake = 1.0
emergency_brake = 1.5
max_traction = 1.5
[convoys]""",
        )
    )
    shorten(metro_copy, 700.0)
    out = tmp_path / "het"
    assert main(["run", str(metro_copy), "--out", str(out), "--no-progress"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["collisions"] == 0
    assert summary["min_rbd_margin_m"] >= -0.01
    traj = read_table(out, "trajectory")
    c00 = traj[traj.train.str.startswith("c00.")].groupby("train").position.max()
    assert c00["c00.0"] > 5000.0 and c00["c00.2"] > 5000.0  # the convoy runs together


@pytest.mark.parametrize("name", ["metro_line_one_way", "metro_mixed"])
def test_nominal_service_brakes_at_most_at_service_braking(name, tmp_path):
    """No fault, no delay: no follower brakes beyond its SB and SUMO prints no emergency-
    braking warning (before: 12 per metro_line_one_way run at S07, 80 on a mixed line)."""
    src = ROOT / "sumo_scenarios" / name
    folder = tmp_path / name
    shutil.copytree(src, folder)
    if name == "metro_mixed":  # its sumocfg names metro_line_one_way's files relative to the folder
        shutil.copytree(
            ROOT / "sumo_scenarios" / "metro_line_one_way", tmp_path / "metro_line_one_way"
        )
    shorten(folder, 1300.0)
    out = tmp_path / "out"
    assert main(["run", str(folder), "--out", str(out), "--no-progress"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["collisions"] == 0 and s["min_rbd_margin_m"] >= -0.01
    assert s["follower_eb_steps"] == 0, s["follower_eb_steps"]
    assert s["sumo_emergency_braking_warnings"] == 0
    sb = max(t["service_brake"] for t in _trains(folder))
    assert s["max_follower_decel_mps2"] <= sb + 1e-6
    stations = {st["station"] for st in s["stations"]}
    assert "S07" in stations  # the run reaches the station where the old controller used EB


def _trains(folder):
    from vc_traci.config import load_scenario

    sc = load_scenario(folder)
    return [sc.train_for(sc.vehicles[t].vtype).as_dict() for c in sc.convoys for t in c[1:]]
