"""Sweep spec validation and resume: finished runs are never repeated."""

import csv
import subprocess
import sys

import pandas as pd
import pytest

from analysis.__main__ import main as analysis_main
from vc_traci.errors import ConfigError
from vc_traci.studies import sweep

SPEC = """scenario = "{scenario}"
duration_s = 300.0
n_convoys = 3
warmup_s = 0.0
theory = false
[grid]
convoy_size = [2, 3]
"""


def write_spec(tmp_path, scenario, text=SPEC):
    p = tmp_path / "spec.toml"
    p.write_text(text.format(scenario=scenario))
    return p


def test_spec_errors_name_the_field(tmp_path, metro_copy):
    with pytest.raises(ConfigError, match=r"spec\.toml: grid\.speed: unknown parameter"):
        sweep.load_spec(write_spec(tmp_path, metro_copy, SPEC + "speed = [1]\n"))
    with pytest.raises(ConfigError, match=r"grid\.convoy_size: must be a non-empty list"):
        sweep.load_spec(write_spec(tmp_path, metro_copy, SPEC.replace("[2, 3]", "[]")))
    with pytest.raises(ConfigError, match=r"scenario: no such folder"):
        sweep.load_spec(write_spec(tmp_path, tmp_path / "none"))


def test_grid_points_have_stable_ids(tmp_path, metro_copy):
    spec = sweep.load_spec(write_spec(tmp_path, metro_copy))
    a, b = sweep.grid_points(spec), sweep.grid_points(spec)
    assert len(a) == 2 and [p["run_id"] for p in a] == [p["run_id"] for p in b]
    assert len({p["run_id"] for p in a}) == 2


def test_results_file_drops_a_torn_last_line(tmp_path):
    path = tmp_path / "results.csv"
    path.write_text("run_id,x\nabc,1\ndef,2\ngh")  # killed while appending the third row
    rf = sweep.ResultsFile(path, ["run_id", "x"])
    rf.append({"run_id": "zzz", "x": 3})
    rows = list(csv.DictReader(path.open()))
    assert [r["run_id"] for r in rows] == ["abc", "def", "zzz"]


def test_resume_skips_finished_runs(tmp_path, metro_copy):
    spec_path = write_spec(tmp_path, metro_copy)
    out = tmp_path / "sweep"
    first = sweep.grid_points(sweep.load_spec(spec_path))[0]
    # A sweep killed after its first run: that row is in results.csv.
    params = ["run_id", "mode", "duration_s", "n_convoys", "n_trains", "convoy_size"]
    rf = sweep.ResultsFile(out / "results.csv", params + sweep.METRICS)
    rf.append({**{k: first[k] for k in params}, "trains_per_h": -1.0})
    r = sweep.run_sweep(spec_path, out, workers=1, progress=False)
    assert (r["runs"], r["skipped"], r["ran"], r["failed"]) == (2, 1, 1, [])
    rows = sweep.read_results(out / "results.csv")
    assert len(rows) == 2
    assert [r["trains_per_h"] for r in rows if r["run_id"] == first["run_id"]] == ["-1.0"]
    new = [r for r in rows if r["run_id"] != first["run_id"]][0]
    assert float(new["trains_per_h"]) > 0 and new["collisions"] == "0"
    again = sweep.run_sweep(spec_path, out, workers=1, progress=False)
    assert (again["skipped"], again["ran"]) == (2, 0)


@pytest.mark.parametrize(
    "text, message",
    [
        (SPEC + "signalling = ['moving_block']\n", None),  # documented: must be accepted
        (SPEC.replace("[2, 3]", "[2.5]"), r"grid\.convoy_size\[0\]: must be an integer"),
        (SPEC.replace("[2, 3]", "[0]"), r"grid\.convoy_size\[0\]: must be >= 1"),
        (SPEC + "mode = ['flying']\n", r"grid\.mode\[0\]: must be one of"),
        (SPEC + "platforms = ['huge']\n", r"grid\.platforms\[0\]: must be one of"),
        (SPEC + "signalling = ['radio']\n", r"grid\.signalling\[0\]: must be one of"),
        (SPEC + "station_policy = ['nope']\n", r"grid\.station_policy\[0\]: must be one of"),
        (SPEC + "tau_s = [nan]\n", r"grid\.tau_s\[0\]: must be a finite number, got nan"),
        (SPEC.replace("n_convoys = 3", "n_convoys = 2.5"), r"n_convoys: must be an integer"),
        (SPEC.replace("300.0", "1e9"), r"duration_s: must be <= 1e\+06"),
        (SPEC.replace("[2, 3]", "[2, 2]"), r"grid\.convoy_size: has a value twice"),
        (SPEC.replace("[grid]\nconvoy_size = [2, 3]\n", "grid = 5\n"), r"grid: must be a table"),
    ],
)
def test_spec_is_strict(tmp_path, metro_copy, text, message):
    path = write_spec(tmp_path, metro_copy, text)
    if message is None:
        assert sweep.load_spec(path)["grid"]["signalling"] == ["moving_block"]
    else:
        with pytest.raises(ConfigError, match=message):
            sweep.load_spec(path)


GRID_SPEC = """scenario = "{scenario}"
duration_s = 200.0
n_convoys = 2
warmup_s = 0.0
theory = false
[grid]
mode = ["fixed_block", "moving_block", "virtual_coupling"]
convoy_size = [1, 2]
platforms = ["train", "convoy"]
"""


def test_grid_over_mode_convoy_size_and_platforms_runs(tmp_path, metro_copy):
    """mode is a grid key, convoy_size 1 is independent trains (a VC convoy of one has no
    followers), platforms is passed on; every point validates and runs."""
    from vc_traci.config import load_scenario

    spec_path = write_spec(tmp_path, metro_copy, GRID_SPEC)
    points = sweep.check_points(sweep.load_spec(spec_path))
    assert len(points) == 12 and len({p["run_id"] for p in points}) == 12
    one = next(p for p in points if p["mode"] == "virtual_coupling" and p["convoy_size"] == 1)
    folder = sweep.point_scenario(load_scenario(metro_copy), one, tmp_path / "one")
    alone = load_scenario(folder)  # [convoys] explicit with single-train lists loads
    assert [len(c) for c in alone.convoys] == [1, 1] and alone.predecessor == {}

    out = tmp_path / "out"
    r = sweep.run_sweep(spec_path, out, workers=2, progress=False)
    assert (r["runs"], r["ran"], r["failed"]) == (12, 12, [])
    rows = sweep.read_results(out / "results.csv")
    assert sorted(r["run_id"] for r in rows) == sorted(p["run_id"] for p in points)
    assert list(rows[0])[:7] == [
        "run_id",
        "mode",
        "duration_s",
        "n_convoys",
        "n_trains",
        "convoy_size",
        "platforms",
    ]
    for row in rows:
        assert row["collisions"] == "0" and float(row["trains_per_h"]) > 0
        assert row["bottleneck"].startswith("S") and int(row["passes"]) > 0
        assert row["theory_trains_per_h"] == ""  # theory = false
    assert (out / "throughput_vs_mode.png").is_file()
    # Sizes 1 and 2 per mode and platform rule: the capacity curve, also redrawn by analysis.
    curve = pd.read_csv(out / "capacity_curve.csv")
    assert len(curve) == 12 and set(curve["convoy_size"]) == {1, 2}
    (out / "capacity_curve.png").unlink()
    assert analysis_main([str(out)]) == 0 and (out / "capacity_curve.png").is_file()


def test_signalling_applies_to_vc_convoys():
    moving = ["--railsignal-moving-block", "true"]
    vc = {"mode": "virtual_coupling"}
    assert sweep.point_sumo_args(vc) == []
    assert sweep.point_sumo_args({**vc, "signalling": "moving_block"}) == moving
    assert sweep.point_sumo_args({"mode": "moving_block"}) == moving
    # Not an error, it just does not matter: independent trains follow their mode's signals.
    assert sweep.point_sumo_args({"mode": "fixed_block", "signalling": "moving_block"}) == []


@pytest.mark.parametrize(
    "grid, message",
    [
        ("convoy_size = [2, 0]", r"grid\.convoy_size\[1\]: must be >= 1"),
        ("mode = ['virtual_coupling', 'flying']", r"grid\.mode\[1\]: must be one of"),
        ("platforms = ['train', 'huge']", r"grid\.platforms\[1\]: must be one of"),
        # 6 trains standing 10 m apart (650 m) do not fit the 340 m platforms as they are.
        (
            "convoy_size = [2, 6]",
            r"at grid point convoy_size=6: .*is 650 m long.*platform 'S01'.*340 m",
        ),
        # A generated scenario that does not load: d0_m > 0 passes the grid, vc.toml wants >= 1e-3.
        ("d0_m = [10.0, 0.0005]", r"grid: at grid point d0_m=0\.0005: its scenario does not load"),
    ],
)
def test_a_bad_grid_point_stops_the_sweep_before_any_run(tmp_path, metro_copy, grid, message):
    import re

    from vc_traci.cli import main

    text = f'scenario = "{metro_copy}"\nduration_s = 100.0\nn_convoys = 2\n[grid]\n{grid}\n'
    spec_path = tmp_path / "spec.toml"
    spec_path.write_text(text)
    out = tmp_path / "out"
    proc = subprocess.run(
        [sys.executable, "-m", "vc_traci", "sweep", str(spec_path), "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {spec_path}: "), proc.stderr
    assert re.search(message, lines[0]), lines[0]
    assert not out.exists()
    # run_sweep itself (no CLI) checks the whole grid before it writes anything too.
    with pytest.raises(ConfigError, match=message):
        sweep.run_sweep(spec_path, out, progress=False)
    assert not (out / "results.csv").exists()
    assert main(["sweep", str(spec_path), "--out", str(out)]) == 2
