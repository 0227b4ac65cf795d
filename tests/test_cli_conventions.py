"""The CLI behaves like a SUMO tool (issue 9): command list, --version, defaults in --help,
a .sumocfg as the scenario, provenance and figures from run, any working directory, --gui
without a display."""

import json
import os
import stat
import subprocess
import sys

import pytest

from vc_traci.cli import build_parser, main


def test_no_command_prints_the_command_list(capsys):
    assert main([]) == 0
    out = capsys.readouterr().out
    for command in ("run", "compare", "sweep", "paper", "safety-table", "bench"):
        assert command in out


def test_version(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["--version"])
    assert exit_.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith("vc_traci ") and "libsumo" in out


def test_every_option_with_a_default_shows_it_in_help():
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    for name, p in sub.choices.items():
        text = p.format_help()
        for action in p._actions:
            if action.default not in (None, False) and action.help and action.dest != "help":
                assert "(default:" in text, (name, action.dest)


def test_run_accepts_the_sumocfg_and_writes_provenance_and_figures(metro_copy, tmp_path, capsys):
    out = tmp_path / "out"
    cfg = metro_copy / "metro.sumocfg"
    assert main(["run", str(cfg), "--out", str(out), "--end", "200", "--no-progress"]) == 0
    printed = capsys.readouterr().out
    for name in ("train_graph.png", "rbd_margin.png", "throughput.png"):
        assert (out / name).is_file() and f"figure: {out / name}" in printed
    s = json.loads((out / "summary.json").read_text())
    prov = s["provenance"]
    assert set(prov["versions"]) >= {"vc_traci", "sumo"}
    assert os.path.isabs(prov["scenario_path"]) and len(prov["scenario_sha256"]) == 64
    assert prov["controller"]["formulation"] == "discrete"
    assert prov["command_line"][:3] == ["python", "-m", "vc_traci"]
    assert (out / "vc.toml").read_text() == (metro_copy / "vc.toml").read_text()
    assert s["convoys"]["c00"] == ["c00.0", "c00.1", "c00.2"]
    # python -m analysis draws the same figures again from the saved outputs.
    from analysis.__main__ import main as analysis_main

    for name in ("train_graph.png", "rbd_margin.png", "throughput.png"):
        (out / name).unlink()
    assert analysis_main([str(out)]) == 0
    for name in ("train_graph.png", "rbd_margin.png", "throughput.png"):
        assert (out / name).is_file()
    # Output files get the umask's permissions, not mkstemp's 0600.
    umask = os.umask(0)
    os.umask(umask)
    for name in ("summary.json", "trajectory.parquet", "stations.parquet", "train_graph.png"):
        assert stat.S_IMODE((out / name).stat().st_mode) == 0o666 & ~umask, name


def test_runs_from_any_directory_with_a_shipped_scenario_name(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["run", "metro_line_one_way", "--out", "o", "--end", "30", "--no-plots"]) == 0
    assert (tmp_path / "o" / "summary.json").is_file()


def test_gui_without_a_display_fails_fast_with_one_line(metro_copy, tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    proc = subprocess.run(
        [sys.executable, "-m", "vc_traci", "run", str(metro_copy), "--gui", "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        env=env,
        timeout=60,
    )
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "display" in lines[0].lower(), proc.stderr
    # Refused before SUMO or traci start (no 60 s of "Retrying"): no output folder either.
    assert "Retrying" not in proc.stdout + proc.stderr
    assert not (tmp_path / "sumo").exists()


@pytest.mark.parametrize(
    "sumo_args, says",
    [("--step-length 0.2", "step_length_s"), ('--bogus "x', "closing quotation")],
)
def test_bad_sumo_args_are_one_line(sumo_args, says, tmp_path, capsys):
    try:
        code = main(
            [
                "run",
                "metro_line_one_way",
                "--end",
                "10",
                "--out",
                str(tmp_path),
                "--sumo-args",
                sumo_args,
            ]
        )
    except SystemExit as exit_:  # argparse's own usage errors
        code = exit_.code
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and says in err[0], err
    assert not (tmp_path / "summary.json").exists()


def test_sumo_args_reach_sumo(tmp_path):
    fcd = tmp_path / "fcd.xml"
    out = tmp_path / "out"
    args = [
        "run",
        "metro_line_one_way",
        "--end",
        "20",
        "--out",
        str(out),
        "--no-plots",
        "--seed",
        "3",
    ]
    assert main([*args, "--sumo-args", f"--fcd-output {fcd}"]) == 0
    assert fcd.is_file() and "<fcd-export" in fcd.read_text()
