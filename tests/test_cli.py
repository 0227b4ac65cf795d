import json
import subprocess
import sys

import pandas as pd

from vc_traci.cli import main
from vc_traci.standalone import TRAJECTORY_COLUMNS


def test_paper_command_writes_every_output(tmp_path, capsys):
    assert main(["paper", "--out", str(tmp_path)]) == 0
    table = capsys.readouterr().out
    assert "nominal" in table and "delay" in table
    for case in ("nominal", "delay"):
        d = tmp_path / case
        df = pd.read_csv(d / "trajectory.csv")
        assert list(df.columns) == TRAJECTORY_COLUMNS
        assert len(df) == 3 * 10001
        leader = df[df.train == 0]
        assert leader["pred_position_rx"].isna().all() and leader["gap"].isna().all()
        summary = json.loads((d / "summary.json").read_text())
        assert set(summary["followers"]) == {"1", "2"}
        assert set(summary["followers"]["1"]) == {
            "min_margin",
            "max_margin",
            "final_gap",
            "max_gap",
            "infeasible_steps",
        }
        assert summary["mean_step_us"] > 0
        for png in ("velocity.png", "spacing.png", "force.png"):
            assert (d / png).read_bytes()[:4] == b"\x89PNG"
    assert not list(tmp_path.rglob("*.tmp*"))
    delayed = pd.read_csv(tmp_path / "delay" / "trajectory.csv")
    assert delayed[delayed.train == 1]["delayed"].any()
    assert not pd.read_csv(tmp_path / "nominal" / "trajectory.csv")["delayed"].any()


def test_bench_json_last_line(capsys):
    assert main(["bench", "--json", "--sizes", "2", "10", "--steps", "20", "--repeats", "1"]) == 0
    last = capsys.readouterr().out.strip().splitlines()[-1]
    data = json.loads(last)
    assert set(data) == {"exact", "osqp"} and set(data["exact"]) == {"2", "10"}
    assert all(v > 0 for b in data.values() for v in b.values())


def test_bad_parameter_is_one_line_exit_2(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "vc_traci", "paper", "--out", str(tmp_path), "--dt", "-1"],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2
    assert proc.stderr.strip().count("\n") == 0 and "dt" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not list(tmp_path.iterdir())
