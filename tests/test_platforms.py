"""lengthen_platforms on metro_line_one_way: real netconvert, then one train through the
rebuilt net."""

import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from vc_traci.errors import ConfigError
from vc_traci.sumo.platforms import lengthen_platforms

METRO = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "metro_line_one_way"
STATIONS = [f"S{i:02d}" for i in range(1, 13)]


@pytest.fixture
def metro(tmp_path):
    d = tmp_path / "metro_line_one_way"
    shutil.copytree(METRO, d)
    routes = ET.parse(d / "metro.rou.xml").getroot()
    return d, routes, routes.find("route").get("edges").split()


def _stops(add_file):
    return {s.get("id"): s for s in ET.parse(add_file).getroot().iter("trainStop")}


def test_440_m_platforms_everywhere(metro, tmp_path):
    import sumolib

    d, routes, edges = metro
    out = tmp_path / "out"
    result = lengthen_platforms(
        d / "metro.net.xml", [d / "metro.add.xml"], edges, dict.fromkeys(STATIONS, 440.0), out
    )
    old = sumolib.net.readNet(str(d / "metro.net.xml"))
    new = sumolib.net.readNet(str(out / "metro.net.xml"))
    assert {e.getID() for e in new.getEdges()} == {e.getID() for e in old.getEdges()}
    assert sum(new.getEdge(e).getLength() for e in edges) == pytest.approx(
        sum(old.getEdge(e).getLength() for e in edges), abs=0.1
    )
    # S01 (endPos 440) already fits; every other station edge gains 440 - 345 + 0.5 slack
    assert new.getEdge("e00_S01").getLength() == pytest.approx(455.0)
    stops = _stops(out / "metro.add.xml")
    for sid in STATIONS:
        start, end = float(stops[sid].get("startPos")), float(stops[sid].get("endPos"))
        lane_m = new.getLane(stops[sid].get("lane")).getLength()
        assert end - start == pytest.approx(440.0)
        assert (start, end) == pytest.approx(result["stations"][sid])
        assert 0.0 <= start and end <= lane_m
        if sid != "S01":
            assert lane_m == pytest.approx(455.5)
            assert end == pytest.approx(440.5)
    assert set(result["edge_shift_m"]) == {s.get("lane")[:-2] for s in stops.values()} - {"e00_S01"}
    # the 300 m S03 -> S04 stretch (one edge) gives the 95.5 m
    assert new.getEdge("e07").getLength() == pytest.approx(204.5)
    assert result["edge_scale"]["e07"] == pytest.approx(204.5 / 300.0)
    assert new.getNode("n08").getType() == "rail_signal"

    # one train through the rebuilt net stops at all 12 platforms, front at endPos
    train = routes.find("vehicle")
    for extra in routes.findall("vehicle")[1:]:
        routes.remove(extra)
    ET.ElementTree(routes).write(out / "one.rou.xml")
    proc = subprocess.run(
        [sumolib.checkBinary("sumo"), "-n", "metro.net.xml", "-a", "metro.add.xml",
         "-r", "one.rou.xml", "--stop-output", "stops.xml", "--end", "3000", "--no-step-log"],
        cwd=out, capture_output=True, text=True, check=True,
    )  # fmt: skip
    assert "Warning" not in proc.stdout + proc.stderr
    served = [s for s in ET.parse(out / "stops.xml").getroot().iter("stopinfo")]
    assert [s.get("busStop") for s in served] == STATIONS
    assert all(s.get("id") == train.get("id") for s in served)
    for s in served[1:]:  # S01 is the departure stop (front at departPos 440)
        assert float(s.get("pos")) == pytest.approx(440.5, abs=0.5)


def test_no_room_for_660_m_at_s04(metro, tmp_path):
    d, _, edges = metro
    with pytest.raises(ConfigError) as err:
        lengthen_platforms(
            d / "metro.net.xml", [d / "metro.add.xml"], edges, {"S04": 660.0}, tmp_path / "out"
        )
    msg = str(err.value)
    assert "metro.add.xml" in msg and "trainStop S04" in msg
    assert "660.0 m platform needs 315.0 m more" in msg
    assert "the 300.0 m between S03's exit and S04's home signal leave room for 280.0 m" in msg
    assert not (tmp_path / "out" / "metro.net.xml").exists()


def test_station_on_the_first_edge_moves_the_first_node(metro, tmp_path):
    import sumolib

    d, _, edges = metro
    out = tmp_path / "out"
    result = lengthen_platforms(
        d / "metro.net.xml", [d / "metro.add.xml"], edges, {"S01": 500.0}, out
    )
    new = sumolib.net.readNet(str(out / "metro.net.xml"))
    assert result["edge_shift_m"] == {"e00_S01": pytest.approx(60.5)}
    assert result["edge_scale"] == {}
    assert new.getNode("n00").getCoord() == pytest.approx((-60.5, 0.0))
    assert new.getEdge("e00_S01").getLength() == pytest.approx(515.5)
    assert result["stations"]["S01"] == pytest.approx((0.5, 500.5))
    assert float(_stops(out / "metro.add.xml")["S02"].get("startPos")) == 5.0
