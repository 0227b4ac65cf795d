"""Runs that end by themselves and keep what they did: ``--end``, the deadlock stop (exit code 3),
outputs streamed to partial files during the run (``*.partial/`` parquet parts or
``*.partial.csv``), ``PARTIAL.json`` after SIGINT/SIGTERM (exit code 130), partial files that
pandas reads after SIGKILL, in either format."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pyarrow.parquet as pq
import pytest

from vc_traci.config import load_scenario
from vc_traci.outputs import (
    SUMO_TRAJECTORY_COLUMNS,
    TABLES,
    find_table,
    part_files,
    read_csv_whole_lines,
    read_table,
)
from vc_traci.sumo.runner import run_scenario

ROOT = Path(__file__).resolve().parents[1]
PARTIALS = ("trajectory.partial.csv", "stations.partial.csv", "passes.partial.csv")
PARQUET_PARTIALS = ("trajectory.partial", "stations.partial", "passes.partial", "headways.partial")


def _no_partial_tables(out: Path) -> bool:
    return all(find_table(out, t, partial=True) is None for t in TABLES)


VTYPE = """  <vType id="metro" vClass="subway" length="100" minGap="10" maxSpeed="30" decel="1.5"
         emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom" mass="383000"
         massFactor="1" maxTraction="766.0" maxPower="30000" resCoef_constant="4.50408"
         resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/>
  <route id="r" edges="track"/>
"""
# No end time anywhere: the run has to stop by itself.
CFG = """<configuration>
  <input><net-file value="straight.net.xml"/><route-files value="straight.rou.xml"/></input>
  <processing><collision.mingap-factor value="0"/></processing>
</configuration>"""


def _scenario(straight, folder: Path, vehicles: str, convoys: str, deadlock_after_s=30.0):
    folder.mkdir(parents=True)
    shutil.copy(straight / "straight.net.xml", folder)
    (folder / "straight.rou.xml").write_text(f"<routes>\n{VTYPE}{vehicles}</routes>\n")
    (folder / "straight.sumocfg").write_text(CFG)
    (folder / "vc.toml").write_text(
        f'sumocfg = "straight.sumocfg"\nstep_length_s = 0.1\n'
        f"deadlock_after_s = {deadlock_after_s!r}\n"
        f'[controller]\nformulation = "discrete"\n[convoys]\nexplicit = {convoys}\n'
    )
    return folder


@pytest.fixture
def blocked(straight_scenario, tmp_path):
    """A leader that stops for 10^6 s in the middle of the track, its follower behind it."""
    return _scenario(
        straight_scenario,
        tmp_path / "blocked",
        '  <vehicle id="t.0" type="metro" route="r" depart="0" departPos="420" departSpeed="0">\n'
        '    <stop lane="track_0" endPos="1500" duration="1000000"/>\n  </vehicle>\n'
        '  <vehicle id="t.1" type="metro" route="r" depart="0" departPos="200" departSpeed="0"'
        ' insertionChecks="none"/>\n',
        '[["t.0", "t.1"]]',
    )


def test_end_overrides_the_scenario(tmp_path):
    """metro_line_one_way ends at 7200 s in its sumocfg; --end 60 stops at 60 s."""
    out = tmp_path / "out"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "vc_traci",
            "run",
            "metro_line_one_way",
            "--out",
            str(out),
            "--end",
            "60",
        ]
        + ["--no-plots", "--no-progress"],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["sim_s"] == pytest.approx(60.0) and s["ended"] == "end_time"
    assert s["deadlock"] is None
    traj = read_table(out, "trajectory")
    assert traj["time"].max() <= 60.0
    assert _no_partial_tables(out)
    assert not (out / "PARTIAL.json").exists()


def test_deadlock_stops_the_run_exit_3(blocked, tmp_path):
    """No end time; the follower waits behind a leader stopped for 10^6 s: 30 s after the last
    movement the run stops, writes its outputs and summary.json (ended: deadlock), exit 3."""
    out = tmp_path / "out"
    proc = subprocess.run(
        [sys.executable, "-m", "vc_traci", "run", str(blocked), "--out", str(out)]
        + ["--no-plots", "--no-progress"],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert proc.returncode == 3, proc.stderr
    lines = [x for x in proc.stderr.splitlines() if x.startswith("deadlock:")]
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("deadlock: no train has moved for 30 s at t = ")
    assert "2 trains on the network, e.g. 't.0' on edge track, 't.1' on edge track" in lines[0]
    s = json.loads((out / "summary.json").read_text())
    assert s["ended"] == "deadlock" and s["deadlock"]["trains_on_network"] == 2
    # The leader stops about 75 s in; the follower closes up behind it; 30 s later: stop.
    assert 60.0 < s["sim_s"] < 200.0, s["sim_s"]
    traj = read_table(out, "trajectory")
    assert list(traj.columns) == SUMO_TRAJECTORY_COLUMNS and traj["time"].max() <= s["sim_s"]
    assert _no_partial_tables(out)


def test_deadlock_after_on_the_command_line(blocked, tmp_path):
    """--deadlock-after overrides vc.toml's deadlock_after_s."""
    out = tmp_path / "out"
    proc = subprocess.run(
        [sys.executable, "-m", "vc_traci", "run", str(blocked), "--out", str(out)]
        + ["--no-plots", "--no-progress", "--deadlock-after", "12.5"],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert proc.returncode == 3, proc.stderr
    assert "deadlock: no train has moved for 12 s" in proc.stderr or (
        "deadlock: no train has moved for 13 s" in proc.stderr
    )
    assert json.loads((out / "summary.json").read_text())["deadlock"]["after_s"] == 12.5


def test_long_dwell_and_empty_network_are_no_deadlock(straight_scenario, tmp_path):
    """deadlock_after_s = 30 s: a 60 s dwell while another train runs, then 200 s with an empty
    network until a train departs: no deadlock; the run ends when no train is left."""
    d = _scenario(
        straight_scenario,
        tmp_path / "quiet",
        '  <vehicle id="a" type="metro" route="r" depart="0" departPos="420" departSpeed="0">\n'
        '    <stop lane="track_0" endPos="1000" duration="60"/>\n  </vehicle>\n'
        '  <vehicle id="b" type="metro" route="r" depart="0" departPos="2500" departSpeed="0"'
        ' insertionChecks="none"/>\n'
        '  <vehicle id="c" type="metro" route="r" depart="600" departPos="420" departSpeed="0"/>\n',
        '[["a"], ["b"], ["c"]]',
    )
    out = tmp_path / "out"
    s = run_scenario(load_scenario(d), out, progress=False).summary
    assert s["ended"] == "no_vehicles" and s["deadlock"] is None
    traj = read_table(out, "trajectory")
    span = traj.groupby("train")["time"].agg(["min", "max"])
    assert (traj[traj.train == "a"]["speed"] < 0.01).sum() >= 55  # a dwelt about 60 s ...
    assert span.loc["b", "max"] > 100.0  # ... while b ran
    assert span.loc["c", "min"] - span.loc["a", "max"] > 200.0  # then an empty network
    assert s["sim_s"] > 700.0  # and c ran to the end of the track


def _start(out: Path, fmt: str = "parquet"):
    return subprocess.Popen(
        [sys.executable, "-m", "vc_traci", "run", "metro_line_one_way", "--out", str(out)]
        + ["--no-plots", "--no-progress", "--format", fmt],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=ROOT,
    )


def _rows(path: Path) -> int:
    """Lines of a streamed CSV, rows of the whole parts of a streamed parquet folder."""
    if path.is_dir():
        return sum(pq.ParquetFile(p).metadata.num_rows for p in part_files(path))
    return path.read_bytes().count(b"\n") if path.is_file() else 0


def _wait_for_rows(proc, path: Path, rows: int, timeout_s: float = 300.0) -> None:
    """Until the streamed ``path`` holds at least ``rows`` lines or rows (some flushes
    happened). ``timeout_s`` is a hang guard, not a measurement."""
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < timeout_s:
        assert proc.poll() is None, proc.communicate()
        if _rows(path) > rows:
            return
        time.sleep(0.1)
    proc.kill()
    raise AssertionError(f"{path} did not grow to {rows} lines in {timeout_s} s")


def test_sigkill_leaves_partial_csv_files_pandas_reads(tmp_path):
    out = tmp_path / "out"
    proc = _start(out, "csv")
    traj = out / "trajectory.partial.csv"
    _wait_for_rows(proc, traj, 2000)
    os.kill(proc.pid, signal.SIGKILL)
    proc.communicate()
    assert proc.returncode == -signal.SIGKILL
    assert not (out / "summary.json").exists() and not (out / "PARTIAL.json").exists()
    for name in PARTIALS:
        plain = pd.read_csv(out / name)  # plain pandas reads it ...
        whole = read_csv_whole_lines(out / name)  # ... and this one drops a torn last line
        assert len(whole) <= len(plain) <= len(whole) + 1
    frame = read_csv_whole_lines(traj)
    assert list(frame.columns) == SUMO_TRAJECTORY_COLUMNS and len(frame) >= 2000
    assert frame["time"].is_monotonic_increasing and frame["speed"].notna().all()
    # A torn last line (a kill in the middle of a write) is left out.
    torn = tmp_path / "torn.csv"
    text = traj.read_bytes()
    torn.write_bytes(text + text.splitlines(keepends=True)[-1][:7])
    assert len(read_csv_whole_lines(torn)) == len(frame)
    # python -m analysis draws the partial folder, its figures titled "(partial)".
    proc = subprocess.run(
        [sys.executable, "-m", "analysis", str(out)], capture_output=True, text=True, cwd=ROOT
    )
    assert proc.returncode == 0, proc.stderr
    assert (out / "train_graph.png").is_file() and (out / "vc.toml").is_file()


def test_sigkill_halfway_leaves_readable_partial_parquet(tmp_path):
    """SIGKILL in the middle of a parquet run: every table's part files up to the last flush
    are readable, by plain pandas (the folder) and by read_table; a part being written when
    the kill came (a temporary ".part-*" file) is left out."""
    out = tmp_path / "out"
    proc = _start(out)
    traj = out / "trajectory.partial"
    _wait_for_rows(proc, traj, 2000)
    # (Each flush writes the trajectory's part first: killed just after it, the same flush's
    # first passes part could still be unwritten. Wait for one.)
    _wait_for_rows(proc, out / "passes.partial", 1)
    os.kill(proc.pid, signal.SIGKILL)
    proc.communicate()
    assert proc.returncode == -signal.SIGKILL
    assert not (out / "summary.json").exists() and not (out / "PARTIAL.json").exists()
    assert not (out / "trajectory.parquet").exists()
    # A part torn by the kill: its temporary name is skipped by pandas and read_table.
    (traj / ".part-999999.parquet.tmp").write_bytes(b"PAR1 torn")
    for name in PARQUET_PARTIALS:
        plain = pd.read_parquet(out / name)  # plain pandas reads the folder ...
        assert read_table(out, name.split(".")[0]).equals(plain)  # ... and so does the reader
    frame = read_table(out, "trajectory")
    assert list(frame.columns) == SUMO_TRAJECTORY_COLUMNS and len(frame) >= 2000
    assert frame["time"].is_monotonic_increasing and frame["speed"].notna().all()
    assert not frame.duplicated(["time", "train"]).any()
    assert frame["train"].dtype == "str" and frame["feasible"].dtype == bool
    assert len(read_table(out, "passes")) > 0
    # python -m analysis draws the partial folder, its figures titled "(partial)".
    proc = subprocess.run(
        [sys.executable, "-m", "analysis", str(out)], capture_output=True, text=True, cwd=ROOT
    )
    assert proc.returncode == 0, proc.stderr
    assert (out / "train_graph.png").is_file()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_interrupt_writes_partial_json_exit_130(tmp_path, sig):
    out = tmp_path / "out"
    proc = _start(out)
    _wait_for_rows(proc, out / "trajectory.partial", 2000)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=300)  # a hang guard
    assert proc.returncode == 130, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "partial result in" in lines[0] and str(out) in lines[0], err
    assert not (out / "summary.json").exists()
    partial = json.loads((out / "PARTIAL.json").read_text())
    assert partial["partial"] is True and partial["reason"] == "interrupted"
    assert partial["signal"] == sig.name and partial["sim_s"] > 0
    assert set(PARQUET_PARTIALS) <= set(partial["files"]) and partial["format"] == "parquet"
    assert "*.partial/ (parquet parts)" in lines[0]
    traj = pd.read_parquet(out / "trajectory.partial")
    # Everything up to the stop was flushed: the samples reach the time it stopped at.
    assert len(traj) == partial["rows"]["trajectory"]
    assert traj["time"].max() >= partial["sim_s"] - 1.0
    assert not traj.duplicated(["time", "train"]).any()


def test_progress_bar_survives_a_run_longer_than_expected():
    """A run that goes on past the expected end (a train held longer than the timetable
    says) raises the bar's total instead of crashing tqdm's format (seen on a merge race)."""
    import io

    from vc_traci.sumo import runner

    out = io.StringIO()
    bar = runner._progress(100.0, True, out)
    last = 0.0
    for now in (50.0, 100.0, 110.0, 150.0):
        last = runner._advance(bar, now, last)
    bar.close()
    assert bar.n == 150.0 and bar.total >= 150.0
    assert "150/" in out.getvalue()
