import json
import subprocess
import sys

import pandas as pd
import pytest

from vc_traci.cli import main
from vc_traci.outputs import TRAJECTORY_COLUMNS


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


BAD_OPTIONS = {
    "paper_dt_tiny": (["paper", "--out", "{out}", "--dt", "1e-7"], "argument --dt: must be >="),
    "paper_dt_inf": (["paper", "--out", "{out}", "--dt", "inf"], "argument --dt: must be finite"),
    "paper_dt_nan": (["paper", "--out", "{out}", "--dt", "nan"], "argument --dt: must be finite"),
    "paper_dt_zero": (["paper", "--out", "{out}", "--dt", "0"], "argument --dt: must be >="),
    "paper_dt_huge": (["paper", "--out", "{out}", "--dt", "50"], "argument --dt: must be <= 5"),
    "paper_gain_nan": (
        ["paper", "--out", "{out}", "--class-k-gain", "nan"],
        "argument --class-k-gain: must be finite",
    ),
    "bench_sizes_zero": (["bench", "--sizes", "0"], "argument --sizes: must be >= 1"),
    "bench_steps_text": (["bench", "--steps", "many"], "argument --steps: must be an integer"),
    "bench_repeats_negative": (["bench", "--repeats", "-1"], "argument --repeats: must be >= 1"),
    "bench_too_big": (
        ["bench", "--sizes", "100000", "--steps", "1000"],
        "--steps: 100000 followers x 1000 steps",
    ),
    "bench_run_repeats_zero": (
        ["bench-run", "--repeats", "0", "--end", "inf"],
        "argument --repeats: must be >= 1",
    ),
    "compare_passes_one": (
        ["compare", "sumo_scenarios/metro_line_one_way", "--out", "{out}", "--passes", "1"],
        "argument --passes: must be >= 2",
    ),
    "compare_warmup_inf": (
        ["compare", "sumo_scenarios/metro_line_one_way", "--out", "{out}", "--warmup", "inf"],
        "argument --warmup: must be finite",
    ),
    "compare_sizes_zero": (
        ["compare", "sumo_scenarios/metro_line_one_way", "--out", "{out}", "--sizes", "0-3"],
        "argument --sizes: convoy sizes must be in 1..20",
    ),
    "sweep_workers_zero": (
        [
            "sweep",
            "sumo_scenarios/metro_line_one_way/sweep.toml",
            "--out",
            "{out}",
            "--workers",
            "0",
        ],
        "argument --workers: must be >= 1",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD_OPTIONS))
def test_bad_numeric_option_is_one_line_exit_2(case, tmp_path, capsys):
    args, message = BAD_OPTIONS[case]
    out = tmp_path / "out"
    args = [a.format(out=out) for a in args]
    try:
        code = main(args)
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1 and err.startswith("error: "), err
    assert message in err, err
    assert not out.exists()


OUT_COMMANDS = {
    "run": ["run", "sumo_scenarios/metro_line_one_way", "--no-progress"],
    "paper": ["paper"],
    "compare": ["compare", "sumo_scenarios/metro_line_one_way", "--no-progress"],
    "sweep": ["sweep", "sumo_scenarios/metro_line_one_way/sweep.toml", "--no-progress"],
    "safety-table": ["safety-table", "--no-sumo", "--no-progress"],
}


@pytest.mark.parametrize("command", sorted(OUT_COMMANDS))
def test_unwritable_out_is_one_line_exit_2(command, tmp_path, capsys):
    """--out under a regular file (we run as root, so permissions would not stop us)."""
    blocker = tmp_path / "somefile"
    blocker.write_text("x")
    code = main([*OUT_COMMANDS[command], "--out", str(blocker / "out")])
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1, err
    assert f"error: --out: cannot write to {blocker / 'out'}" in err, err
