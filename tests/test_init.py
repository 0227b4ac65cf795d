"""``python -m vc_traci init DIR`` writes a vc.toml from the folder's SUMO files, which runs."""

import json
import re
import shutil
import sys
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

from vc_traci.cli import main
from vc_traci.config import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "sumo_scenarios"


def copy_without_vc_toml(tmp_path, *names) -> list[Path]:
    """Copies of shipped scenarios (side by side: metro_mixed uses ../metro_line_one_way's
    files)."""
    out = []
    for name in names:
        dst = tmp_path / name
        shutil.copytree(SCENARIOS / name, dst)
        (dst / "vc.toml").unlink()
        out.append(dst)
    return out


def test_init_then_run_on_metro_line_one_way(tmp_path, capsys):
    (folder,) = copy_without_vc_toml(tmp_path, "metro_line_one_way")
    assert main(["init", str(folder)]) == 0
    printed = capsys.readouterr().out
    assert printed.strip() == (
        f"wrote {folder / 'vc.toml'}: 1 vType (metro), 12 convoys (by id_pattern)"
    )
    data = tomllib.loads((folder / "vc.toml").read_text())
    assert data["convoys"] == {"id_pattern": r"^(?P<convoy>c\d+)\.(?P<position>\d+)$"}
    assert data["step_length_s"] == 0.1 and data["controller"]["formulation"] == "discrete"
    assert "t2t" not in data and "# [[t2t.delays]]" in (folder / "vc.toml").read_text()
    metro = data["trains"]["metro"]  # Table I, from the vType's Rail-model attributes
    assert metro["mass_kg"] == 383000.0 and metro["length_m"] == 100.0
    assert (metro["service_brake"], metro["emergency_brake"], metro["max_brake"]) == (1.5, 1.8, 1.8)
    assert metro["max_traction"] == 2.0
    assert (metro["davis_c0"], metro["davis_c1"], metro["davis_c2"]) == (
        0.01176,
        0.00077616,
        1.6e-5,
    )
    scenario = load_scenario(folder)
    assert len(scenario.convoys) == 12 and scenario.convoys[0] == ("c00.0", "c00.1", "c00.2")

    out = tmp_path / "out"
    args = ["run", str(folder), "--end", "600", "--no-plots", "--no-progress", "--out", str(out)]
    assert main(args) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["collisions"] == 0
    assert summary["min_rbd_margin_m"] >= -0.01
    assert summary["followers"] == 24


def test_init_refuses_to_overwrite_without_force(tmp_path, capsys):
    (folder,) = copy_without_vc_toml(tmp_path, "metro_line_one_way")
    (folder / "vc.toml").write_text("# mine\n")
    assert main(["init", str(folder)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"error: {folder / 'vc.toml'}: file: exists; --force overwrites it"
    assert (folder / "vc.toml").read_text() == "# mine\n"
    assert main(["init", str(folder), "--force"]) == 0
    assert load_scenario(folder).convoys
    assert not list(folder.glob(".vc*")) and not list(folder.glob(".vc.toml.*"))


def test_init_on_metro_mixed_derives_its_shipped_trains(tmp_path):
    line, mixed = copy_without_vc_toml(tmp_path, "metro_line_one_way", "metro_mixed")
    assert main(["init", str(mixed)]) == 0
    derived = tomllib.loads((mixed / "vc.toml").read_text())["trains"]
    shipped = tomllib.loads((SCENARIOS / "metro_mixed" / "vc.toml").read_text())["trains"]
    assert set(derived) == set(shipped) == {"metro4", "metro6"}
    for vtype, table in shipped.items():
        for key in ("service_brake", "emergency_brake", "length_m", "mass_kg"):
            assert derived[vtype][key] == table[key], (vtype, key)
    scenario = load_scenario(mixed)
    assert [scenario.vehicles[t].vtype for t in scenario.convoys[0]] == [
        "metro4",
        "metro6",
        "metro4",
    ]


def test_init_groups_ids_without_dots_by_route_and_depart(tmp_path, capsys):
    """Ids with no ``.``: explicit convoys of vehicles with the same route and depart time,
    leader = largest departPos whatever the file order; a vehicle alone stays out."""
    (folder,) = copy_without_vc_toml(tmp_path, "metro_line_one_way")
    routes = folder / "metro.rou.xml"
    text = routes.read_text()
    text = re.sub(r'(?s)\s*<vehicle id="c11\.[12]".*?</vehicle>', "", text)  # c11.0 alone
    # c00's vehicles in reverse file order: the leader is found by departPos, not by order
    blocks = re.findall(r'(?s)<vehicle id="c00\.\d".*?</vehicle>', text)
    assert len(blocks) == 3
    start, end = text.index(blocks[0]), text.index(blocks[2]) + len(blocks[2])
    text = text[:start] + "\n    ".join(reversed(blocks)) + text[end:]
    text = re.sub(r'id="c(\d\d)\.(\d)"', r'id="train\1_\2"', text)
    routes.write_text(text)

    assert main(["init", str(folder)]) == 0
    assert "11 convoys (explicit lists)" in capsys.readouterr().out
    data = tomllib.loads((folder / "vc.toml").read_text())
    explicit = data["convoys"]["explicit"]
    assert explicit[0] == ["train00_0", "train00_1", "train00_2"]
    assert explicit == [[f"train{c:02d}_{k}" for k in range(3)] for c in range(11)]
    scenario = load_scenario(folder)
    assert "train11_0" not in {t for c in scenario.convoys for t in c}
    assert len(scenario.convoys) == 11


def test_init_without_a_single_sumocfg_is_one_line(tmp_path, capsys):
    (folder,) = copy_without_vc_toml(tmp_path, "metro_line_one_way")
    shutil.copy(folder / "metro.sumocfg", folder / "other.sumocfg")
    assert main(["init", str(folder)]) == 2
    err = capsys.readouterr().err.strip()
    assert "found 2 .sumocfg files" in err and "--sumocfg" in err and "\n" not in err
    assert main(["init", str(folder), "--sumocfg", "other.sumocfg"]) == 0
    assert tomllib.loads((folder / "vc.toml").read_text())["sumocfg"] == "other.sumocfg"


def test_init_makes_no_convoy_of_a_flow_and_says_why(tmp_path, capsys):
    """A SUMO flow's vehicles (f_0.0 .. f_0.3) look like a convoy by their ids, but depart a
    period apart: separate services. init makes none of them a convoy, says why in the file,
    and the run keeps every train's own dwells."""
    from conftest import STRAIGHT_CFG, STRAIGHT_EDGES, STRAIGHT_NODES, build_net

    folder = tmp_path / "flow"
    folder.mkdir()
    build_net(folder, "straight", STRAIGHT_NODES, STRAIGHT_EDGES)
    vtype = re.search(r"<vType .*?/>", (ROOT / "tests" / "conftest.py").read_text(), re.S).group(0)
    (folder / "straight.rou.xml").write_text(
        f"""<routes>
  {vtype}
  <route id="r" edges="track"/>
  <flow id="f_0" type="metro" route="r" begin="0" period="132" number="4" departPos="120"
        departSpeed="0">
    <stop busStop="S1" duration="10"/>
    <stop busStop="S2" duration="10"/>
  </flow>
</routes>"""
    )
    (folder / "stops.add.xml").write_text(
        """<additional>
  <trainStop id="S1" lane="track_0" startPos="1500" endPos="1840"/>
  <trainStop id="S2" lane="track_0" startPos="4000" endPos="4340"/>
</additional>"""
    )
    cfg = STRAIGHT_CFG.replace(
        '<route-files value="straight.rou.xml"/>',
        '<route-files value="straight.rou.xml"/><additional-files value="stops.add.xml"/>',
    ).replace('<end value="400"/>', '<end value="1200"/>')
    (folder / "straight.sumocfg").write_text(cfg)
    assert main(["init", str(folder)]) == 0
    assert "0 convoys" in capsys.readouterr().out
    text = (folder / "vc.toml").read_text()
    assert '# not a convoy: ["f_0.0", "f_0.1", "f_0.2", "f_0.3"]: they depart at different' in text
    scenario = load_scenario(folder)
    assert scenario.convoys == () and scenario.coupling.mode == "dynamic"
    out = tmp_path / "out"
    args = ["run", str(folder), "--no-plots", "--no-progress", "--out", str(out)]
    assert main(args) == 0
    stations = json.loads((out / "summary.json").read_text())["stations"]
    assert [s["station"] for s in stations] == ["S1", "S2"]
    # Every station rated: 4 trains passed each (the line is one block: they run 258.5 s apart).
    assert all(s["trains"] == 4 and s["trains_per_h"] > 0 for s in stations), stations
    from vc_traci.outputs import read_table

    dwells = read_table(out, "stations")
    assert len(dwells) == 8 and (dwells["dwell"] >= 9.9).all(), dwells


def test_init_on_a_flow_on_a_ring_keeps_the_flow_apart_and_every_station_is_rated(tmp_path, capsys):
    """A flow of 4 trains on a ring (repeat route, ``until`` stops): init makes no convoy of
    it; the run rates all 4 stations at the timetable's 4 trains per 720 s cycle (20 /h),
    each within 10 % of its passes counted over its window, as SUMO alone does, and every
    train keeps every dwell (>= 20 s, longer where ``until`` holds it)."""
    from conftest import write_flow_ring

    from vc_traci.outputs import read_table

    folder = tmp_path / "ring"
    folder.mkdir()
    write_flow_ring(folder)
    assert main(["init", str(folder)]) == 0
    assert "0 convoys" in capsys.readouterr().out
    assert (
        '# not a convoy: ["f_0.0", "f_0.1", "f_0.2", "f_0.3"]' in (folder / "vc.toml").read_text()
    )
    rates = {}
    for mode in ("vc", "no-vc"):
        out = tmp_path / mode
        args = ["run", str(folder), "--no-plots", "--no-progress", "--out", str(out)]
        assert main(args + (["--no-vc"] if mode == "no-vc" else [])) == 0
        summary = json.loads((out / "summary.json").read_text())
        stations = summary["stations"]
        assert [s["station"] for s in stations] == ["S1", "S2", "S3", "S4"]
        for s in stations:
            counted = s["passes"] / s["window_s"] * 3600.0
            assert s["reliable"] and abs(s["trains_per_h"] - counted) <= 0.1 * counted, s
            assert abs(s["trains_per_h"] - 20.0) < 1e-6, s
        rates[mode] = [s["trains_per_h"] for s in stations]
        assert summary["collisions"] == 0
        dwells = read_table(out, "stations")
        assert dwells["train"].nunique() == 4 and (dwells["dwell"] >= 20.0 - 0.2).all(), dwells
        assert dwells.groupby("train").size().min() >= 4 * 4  # 4 or more laps each
    assert rates["vc"] == rates["no-vc"]
