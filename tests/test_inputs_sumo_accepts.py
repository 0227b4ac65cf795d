"""Input SUMO accepts is accepted, and a default never fails its own documented range: the
additional-file roots SUMO loads, every step length of the documented range, and config errors
that always name their file. Dynamic coupling checks the braking of every possible
predecessor as a static convoy checks its leader's."""

import json
import re

import pytest

from vc_traci.cli import main
from vc_traci.config import load_scenario
from vc_traci.errors import ConfigError


def edit(path, pattern, repl):
    text = path.read_text()
    new = re.sub(pattern, repl, text, count=1)
    assert new != text, f"{pattern!r} not in {path}"
    path.write_text(new)


def test_an_additionals_root_loads_and_runs(metro_copy, tmp_path):
    add = metro_copy / "metro.add.xml"
    text = add.read_text()
    add.write_text(
        text.replace("<additional ", "<additionals ").replace("</additional>", "</additionals>")
    )
    load_scenario(metro_copy)
    out = tmp_path / "out"
    assert (
        main(
            [
                "run",
                str(metro_copy),
                "--out",
                str(out),
                "--end",
                "120",
                "--no-progress",
                "--no-plots",
            ]
        )
        == 0
    )
    s = json.loads((out / "summary.json").read_text())
    assert s["collisions"] == 0 and s["stations"][0]["station"] == "S01"  # its trainStops


@pytest.mark.parametrize("step_s", [0.001, 0.5, 1.0, 2.0, 5.0])
@pytest.mark.parametrize("mode", ["static", "dynamic"])
def test_every_documented_step_length_loads(metro_copy, step_s, mode):
    """0.001 to 5 s: no default (trajectory_every_s, coupling.check_every_s) refuses it."""
    toml = metro_copy / "vc.toml"
    edit(toml, r"step_length_s = 0\.1", f"step_length_s = {step_s}")
    edit(toml, r"trajectory_every_s = 1\.0 .*\n", "")
    if mode == "dynamic":
        edit(toml, r"\[convoys\]", '[coupling]\nmode = "dynamic"\n\n[convoys]')
    s = load_scenario(metro_copy)
    assert s.step_length_s == step_s
    assert s.trajectory_every_s == max(1.0, step_s)
    assert s.coupling.check_every_s == max(1.0, step_s)


def test_a_written_period_below_the_step_is_still_refused(metro_copy):
    edit(metro_copy / "vc.toml", r"step_length_s = 0\.1", "step_length_s = 2.0")
    with pytest.raises(ConfigError, match=r"vc\.toml: trajectory_every_s: must be >= step"):
        load_scenario(metro_copy)


@pytest.mark.parametrize(
    "table", ["[train]\nservice_brake = 1.8", "[trains.metro]\nservice_brake = 1.8"]
)
def test_sb_equal_to_eb_names_the_file(metro_copy, table, capsys):
    toml = metro_copy / "vc.toml"
    text = toml.read_text()
    if table.startswith("[trains"):
        toml.write_text(text.replace("[convoys]", f"{table}\n\n[convoys]"))
    else:
        toml.write_text(text.replace("[train]", table, 1))
    assert main(["run", str(metro_copy), "--end", "10", "--out", str(metro_copy / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(toml) in err[0] and "service_brake: SB_i = 1.8" in err[0], err


def test_dynamic_coupling_refuses_an_eb_below_a_possible_predecessors_braking(metro_copy, capsys):
    """The metro vType brakes at emergencyDecel 1.8 m/s^2; with EB = 1.7 declared, any train
    could become a predecessor whose worst case the RBD does not cover."""
    toml = metro_copy / "vc.toml"
    edit(toml, r"(?s)\[convoys\].*?(?=\[\[t2t)", '[coupling]\nmode = "dynamic"\n\n')
    edit(toml, r"(?s)\[\[t2t\.delays\]\].*", "")
    edit(toml, r"length_m = 100\.0", "length_m = 100.0\nemergency_brake = 1.7\nmax_brake = 1.7")
    assert main(["run", str(metro_copy), "--end", "10", "--out", str(metro_copy / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert "train.emergency_brake: EB = 1.7 m/s^2 is below emergencyDecel = 1.8" in err[0]
    assert "SUMO vType 'metro'" in err[0] and 'mode = "dynamic"' in err[0], err
    assert str(toml) in err[0]
    # Declared honestly, it loads.
    edit(toml, r"emergency_brake = 1\.7\nmax_brake = 1\.7", "emergency_brake = 1.8")
    assert load_scenario(metro_copy).coupling.mode == "dynamic"


def test_collisions_are_never_hidden_by_a_teleport(straight_scenario, tmp_path):
    """run keeps colliding vehicles where they are (warn), whatever the sumocfg says, unless
    --sumo-args chooses another action."""
    from vc_traci.sumo.runner import sumo_args

    s = load_scenario(straight_scenario)
    args = sumo_args(s, tmp_path)
    assert args[args.index("--collision.action") + 1] == "warn"
    args = sumo_args(s, tmp_path, ["--collision.action", "remove"])
    assert args.count("--collision.action") == 1
    assert args[args.index("--collision.action") + 1] == "remove"
