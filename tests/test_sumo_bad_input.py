"""Bad input: one line naming the file and field, exit code 2, no traceback, nothing finished."""

import re
import subprocess
import sys

import pytest

from vc_traci.cli import main


def run_cli(args, capsys):
    code = main(args)
    err = capsys.readouterr().err.strip()
    return code, err


def edit(path, pattern, repl, count=1):
    text = path.read_text()
    new = re.sub(pattern, repl, text, count=count)
    assert new != text, f"pattern {pattern!r} not found in {path}"
    path.write_text(new)


CASES = {
    "malformed_toml": (
        lambda d: (d / "vc.toml").write_text("[controller\nd0_m = 1"),
        r"vc\.toml: syntax: invalid TOML",
    ),
    "missing_convoys": (
        lambda d: edit(d / "vc.toml", r"(?s)\[convoys\].*?(?=\[\[t2t)", ""),
        r"vc\.toml: convoys: missing",
    ),
    "unknown_train": (
        lambda d: edit(d / "vc.toml", r"id_pattern = .*", 'explicit = [["c00.0", "c99.1"]]'),
        r"vc\.toml: convoys\.explicit\[0\]\[1\]: unknown train id 'c99\.1'",
    ),
    "impossible_d0": (
        lambda d: edit(d / "vc.toml", r"d0_m = 10\.0", "d0_m = -5.0"),
        r"vc\.toml: controller\.d0_m: must be a finite number > 0",
    ),
    "brake_below_sb": (
        lambda d: edit(d / "vc.toml", r"length_m = 100\.0", "length_m = 100.0\nmax_brake = 1.0"),
        r"vc\.toml: train\.max_brake: B = 1\.0",
    ),
    "unknown_key": (
        lambda d: edit(d / "vc.toml", r"\[controller\]", "[controller]\nd0 = 3"),
        r"vc\.toml: controller\.d0: unknown controller parameter",
    ),
    "bad_class_k": (
        lambda d: edit(d / "vc.toml", r'class_k = "\w+"', 'class_k = "cubic"'),
        r"vc\.toml: controller\.class_k: must be one of",
    ),
    "delay_bad_follower": (
        lambda d: edit(d / "vc.toml", r'follower = "c03\.1"', 'follower = "c03.0"'),
        r"vc\.toml: t2t\.delays\[0\]\.follower: 'c03\.0' is not a follower",
    ),
    "delay_end_before_start": (
        lambda d: edit(d / "vc.toml", r"end_s = 1020\.0", "end_s = 900.0"),
        r"vc\.toml: t2t\.delays\[0\]\.end_s: must be >",
    ),
    "missing_sumocfg": (
        lambda d: (d / "metro.sumocfg").unlink(),
        r"vc\.toml: sumocfg: file not found",
    ),
    "missing_net": (
        lambda d: (d / "metro.net.xml").unlink(),
        r"metro\.sumocfg: net-file: file not found",
    ),
    "malformed_routes": (
        lambda d: (d / "metro.rou.xml").write_text("<routes><vehicle"),
        r"metro\.rou\.xml: xml: malformed XML",
    ),
    "other_route": (
        lambda d: (
            edit(
                d / "metro.rou.xml",
                r'(<vehicle id="c00\.1"[^>]*?)route="line"',
                r'\1route="short"',
                1,
            )
            or edit(
                d / "metro.rou.xml",
                r"(<route id=\"line\")",
                '<route id="short" edges="e00_S01 e01"/>\n    \\1',
            )
        ),
        r"convoys\[0\]\[1\]: follower 'c00\.1' is on another route",
    ),
    "non_rail": (
        lambda d: (
            edit(
                d / "metro.rou.xml",
                r"(<vehicle id=\"c00\.0\")",
                '<vType id="bus" vClass="bus"/>\n    \\1',
            )
            or edit(d / "metro.rou.xml", r'(<vehicle id="c00\.1" )type="metro"', r'\1type="bus"')
        ),
        r"convoys\[0\]\[1\]: 'c00\.1' is not a rail vehicle",
    ),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input(case, metro_copy, tmp_path, capsys):
    breaker, message = CASES[case]
    breaker(metro_copy)
    out = tmp_path / "out"
    code, err = run_cli(["run", str(metro_copy), "--out", str(out), "--no-progress"], capsys)
    assert code == 2
    assert len(err.splitlines()) == 1, err
    assert re.search(message, err), err
    assert not (out / "summary.json").exists()


def test_missing_folder_and_config(tmp_path, capsys):
    code, err = run_cli(["run", str(tmp_path / "nope")], capsys)
    assert code == 2 and "no such folder" in err
    code, err = run_cli(["run", str(tmp_path)], capsys)
    assert code == 2 and "vc.toml: file: no vc.toml here" in err


def test_no_traceback_from_the_real_entry_point(metro_copy):
    (metro_copy / "vc.toml").write_text("sumocfg = 3\n[convoys]\nid_pattern='x'")
    proc = subprocess.run(
        [sys.executable, "-m", "vc_traci", "run", str(metro_copy)], capture_output=True, text=True
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert "sumocfg: must be a file name" in proc.stderr
