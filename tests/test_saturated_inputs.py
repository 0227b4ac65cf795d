"""Saturated scenarios and the theory on inputs SUMO accepts but metro_line_one_way does not use:
keyword and negative departPos, trainStops without endPos."""

import re
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from vc_traci.config import load_scenario
from vc_traci.errors import ConfigError
from vc_traci.studies import theory
from vc_traci.studies.capacity import write_saturated_scenario

METRO = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "metro_line_one_way"


@pytest.fixture
def metro(tmp_path):
    d = tmp_path / "metro"
    shutil.copytree(METRO, d)
    return d


def _edit(path, pattern, repl):
    text = path.read_text()
    new = re.sub(pattern, repl, text, count=1)
    assert new != text
    path.write_text(new)


def _depart_pos(folder):
    root = ET.parse(folder / "saturated.rou.xml").getroot()
    return [float(v.get("departPos")) for v in root.iter("vehicle")]


def test_keyword_depart_pos_of_the_leader_is_a_one_line_error(metro, tmp_path):
    _edit(metro / "metro.rou.xml", r'(id="c00\.0"[^>]*)departPos="440"', r'\1departPos="base"')
    scenario = load_scenario(metro)  # SUMO's keywords load unchecked
    with pytest.raises(ConfigError, match=r"vehicle\['c00.0'\]\.departPos: .*'base'"):
        write_saturated_scenario(scenario, tmp_path / "out", "fixed_block", 2)


@pytest.mark.parametrize("mode", ["fixed_block", "virtual_coupling"])
def test_negative_depart_pos_counts_from_the_lane_end(metro, tmp_path, mode):
    # e00_S01 is 455 m long: -15 is the shipped departPos 440.
    _edit(metro / "metro.rou.xml", r'(id="c00\.0"[^>]*)departPos="440"', r'\1departPos="-15"')
    scenario = load_scenario(metro)
    folder = write_saturated_scenario(scenario, tmp_path / mode, mode, 2, platforms="as_is")
    pos = _depart_pos(folder)
    if mode == "fixed_block":
        assert pos == pytest.approx([440.0] * 6)
    else:
        assert pos == pytest.approx([440.0, 330.0, 220.0] * 2)


def test_theory_reads_a_trainstop_without_end_pos_as_ending_at_the_lane_end(metro, tmp_path):
    # S12's lane e35_S12 is 360 m long; SUMO's default endPos is the lane's end.
    _edit(metro / "metro.add.xml", r'(id="S12"[^>]*) endPos="345"', r"\1")
    folder = write_saturated_scenario(
        load_scenario(metro), tmp_path / "out", "fixed_block", 2, platforms="as_is"
    )
    line = theory.read_line(folder)
    s12 = next(st for st in line.stations if st.id == "S12")
    s11 = next(st for st in line.stations if st.id == "S11")
    assert s12.end - s12.start == pytest.approx(360.0 - 5.0)
    assert s11.end - s11.start == pytest.approx(340.0)


def test_measure_keeps_numeric_station_and_train_ids_as_strings(tmp_path):
    # SUMO ids such as "1" or "01" are strings; read back from passes.csv they must still
    # match the summary's stations and convoys.
    import json

    from vc_traci.studies.compare import measure

    trains = [str(i) for i in range(1, 25)]
    convoys = {f"c{k}": trains[3 * k : 3 * k + 3] for k in range(8)}
    rows = ["station,train,time"]
    for j, station in enumerate(["01", "2"]):
        for i, t in enumerate(trains):
            rows.append(f"{station},{t},{100.0 * j + 60.0 * (i // 3) + 8.0 * (i % 3)}")
    (tmp_path / "passes.csv").write_text("\n".join(rows) + "\n")
    summary = {
        "convoys": convoys,
        "stations": [{"station": "01", "position_m": 0.0}, {"station": "2", "position_m": 1.0}],
    }
    (tmp_path / "summary.json").write_text(json.dumps(summary))
    stations, cap, _, _ = measure(tmp_path, "virtual_coupling", 10, warmup_s=0.0)
    assert [st["station"] for st in stations] == ["01", "2"]
    assert [st["passes"] for st in stations] == [21, 21]
    assert cap["trains_per_h"] == pytest.approx(3 * 60.0)
    assert cap["convoys_per_h"] == pytest.approx(60.0)


def test_a_killed_compare_leaves_no_run_child_behind(tmp_path):
    # compare runs every mode in a child interpreter (run_in_child); SIGKILL of compare
    # must not leave that child simulating (and writing into --out) on its own.
    import os
    import signal
    import subprocess
    import sys
    import time

    import psutil
    from conftest import orphan_exit_code

    from vc_traci.studies.isolation import EXIT_PARENT_GONE

    folder = write_saturated_scenario(
        load_scenario(METRO), tmp_path / "scenario", "fixed_block", 40, duration_s=20000.0
    )
    code = (
        "import sys; from vc_traci.studies.capacity import run_in_child; "
        "run_in_child(sys.argv[1], sys.argv[2], 'fixed_block')"
    )
    parent = subprocess.Popen([sys.executable, "-c", code, str(folder), str(tmp_path / "run")])
    try:
        deadline = time.monotonic() + 300  # a hang guard, not a measurement
        children = []
        while not children and time.monotonic() < deadline and parent.poll() is None:
            children = psutil.Process(parent.pid).children()
            time.sleep(0.05)
        assert children, "no run child started"

        def kill_parent():
            os.kill(parent.pid, signal.SIGKILL)
            parent.wait()

        assert orphan_exit_code(children[0], kill_parent) == EXIT_PARENT_GONE
    finally:
        if parent.poll() is None:
            parent.kill()


def test_analysis_on_a_compare_folder_without_its_stations_table(tmp_path, capsys):
    from analysis.__main__ import main as analysis_main

    (tmp_path / "comparison.csv").write_text(
        "platforms,mode,convoy_size,trains_per_h,passes,reliable\ntrain,fixed_block,3,40.0,30,True\n"
    )
    assert analysis_main([str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "stations_by_mode.csv: missing" in err
    assert len(err.splitlines()) == 1


def test_analysis_on_a_sweep_of_one_run_says_there_is_nothing_to_draw(tmp_path, capsys):
    from analysis.__main__ import main as analysis_main

    (tmp_path / "results.csv").write_text(
        "run_id,mode,trains_per_h,theory_trains_per_h,passes,reliable\n"
        "abc,fixed_block,51.9,51.9,19,True\n"
    )
    assert analysis_main([str(tmp_path)]) == 0
    assert "nothing to draw" in capsys.readouterr().err


def test_a_warmup_beyond_the_runs_is_refused_before_any_run(tmp_path):
    from vc_traci.studies import sweep
    from vc_traci.studies.compare import HORIZON_S, compare

    with pytest.raises(ConfigError, match=r"--warmup: must be below the runs' horizon"):
        compare(METRO, tmp_path / "cmp", platforms=["train"], warmup_s=HORIZON_S + 1.0)
    assert not (tmp_path / "cmp").exists()
    spec = tmp_path / "spec.toml"
    spec.write_text(
        f'scenario = "{METRO}"\nduration_s = 3600.0\nwarmup_s = 3600.0\n'
        '[grid]\nmode = ["fixed_block"]\n'
    )
    with pytest.raises(ConfigError, match=r"warmup_s: must be below duration_s \(3600 s\)"):
        sweep.load_spec(spec)


def test_a_stop_with_until_and_no_duration_is_refused(metro_copy, tmp_path):
    """The saturated copies all start at t = 0: an absolute `until` would have passed before
    most trains arrive and their dwell would vanish (capacity nearly doubled, no warning)."""
    from vc_traci.config import load_scenario
    from vc_traci.errors import ConfigError
    from vc_traci.studies.capacity import write_saturated_scenario

    rou = metro_copy / "metro.rou.xml"
    text = rou.read_text()
    rou.write_text(
        text.replace('<stop busStop="S02" duration="25"/>', '<stop busStop="S02" until="30"/>', 1)
    )
    with pytest.raises(ConfigError, match=r"stop\['S02'\].*until/ends but no duration"):
        write_saturated_scenario(load_scenario(metro_copy), tmp_path / "s", "fixed_block", 2)
