"""compare on short saturated metro_line_one_way runs, like for like, and analysis redrawing it."""

import pandas as pd
import pytest

from analysis.__main__ import main as analysis_main
from vc_traci.config import load_scenario
from vc_traci.errors import ConfigError
from vc_traci.studies.capacity import platform_length_m, write_saturated_scenario
from vc_traci.studies.compare import COMPARISON_COLUMNS, compare, jobs_for, ratio_table


def _platforms(folder):
    import xml.etree.ElementTree as ET

    root = ET.parse(folder / "metro.add.xml").getroot()
    return {s.get("id"): float(s.get("endPos")) - float(s.get("startPos")) for s in root}


def test_saturated_scenario_loads_and_keeps_convoys(metro_copy, tmp_path):
    s = load_scenario(metro_copy)
    folder = write_saturated_scenario(
        s,
        tmp_path / "sat",
        "virtual_coupling",
        5,
        convoy_size=4,
        duration_s=600.0,
        delays_tau_s=0.4,
        platforms="convoy",
    )
    sat = load_scenario(folder)
    assert len(sat.convoys) == 5 and all(len(c) == 4 for c in sat.convoys)
    assert all(sat.vehicles[v].depart == 0.0 for c in sat.convoys for v in c)
    assert sat.delays and all(d.tau_s == 0.4 for d in sat.delays)
    # 4 trains of 100 m standing 10 m apart + 10 m margin: every platform 440 m long.
    assert list(_platforms(folder).values()) == pytest.approx([440.0] * 12, abs=0.01)
    fb = load_scenario(write_saturated_scenario(s, tmp_path / "fb", "fixed_block", 2))
    assert len(fb.vehicles) == 6


def test_platform_rules_give_every_mode_the_same_platforms(metro_copy, tmp_path):
    s = load_scenario(metro_copy)
    assert platform_length_m([100.0, 100.0, 100.0], 10.0, "convoy") == 330.0
    assert platform_length_m([100.0, 120.0], 10.0, "train") == 130.0
    for rule, length in (("train", 110.0), ("convoy", 330.0)):
        lengths = set()
        for mode in ("fixed_block", "moving_block"):
            folder = write_saturated_scenario(s, tmp_path / rule / mode, mode, 2, platforms=rule)
            lengths |= {round(v, 3) for v in _platforms(folder).values()}
        assert lengths == {length}
    # A convoy on train-long platforms under the convoy policy does not fit: a load error.
    folder = write_saturated_scenario(s, tmp_path / "vc", "virtual_coupling", 2, platforms="train")
    with pytest.raises(ConfigError, match=r"convoys\[0\].*320 m long.*platform 'S01'.*110 m"):
        load_scenario(folder)
    with pytest.raises(ConfigError, match="platforms"):
        write_saturated_scenario(s, tmp_path / "x", "fixed_block", 2, platforms="huge")


def test_jobs_share_independent_runs_on_train_platforms():
    jobs = jobs_for(("train", "convoy"), [1, 2])
    labels = [j.folder for j in jobs]
    assert labels.count("train/fixed_block/size1") == 1
    assert "train/fixed_block/size2" not in labels and "convoy/fixed_block/size2" in labels
    assert {j.policy for j in jobs if j.mode == "virtual_coupling" and j.platforms == "train"} == {
        "sequential"
    }


def test_compare_writes_tables_and_figures(metro_copy, tmp_path):
    out = tmp_path / "cmp"
    table = compare(
        metro_copy,
        out,
        platforms=("train", "convoy"),
        sizes=[2, 3],
        min_passes=4,
        n_convoys=3,
        progress=False,
    )
    assert list(pd.read_csv(out / "comparison.csv").columns) == COMPARISON_COLUMNS
    assert len(table) == 2 + 2 + 2 * 3  # train: fb, mb once, VC per size; convoy: all per size
    assert (table["passes"] >= 4).all() and (table["collisions"] == 0).all()
    assert table["theory_trains_per_h"].notna().all()
    stations = pd.read_csv(out / "stations_by_mode.csv")
    assert set(stations["station"]) == {f"S{k:02d}" for k in range(1, 13)}
    text = ratio_table(table)
    assert "platforms = train" in text and "platforms = convoy" in text and "/moving" in text
    for name in (
        "throughput_train.png",
        "throughput_convoy.png",
        "train_graph_convoy_virtual_coupling.png",
        "capacity_curve.png",
    ):
        assert (out / name).read_bytes()[:4] == b"\x89PNG"
    assert set(pd.read_csv(out / "capacity_curve.csv")["convoy_size"]) == {2, 3}
    (out / "capacity_curve.png").unlink()
    assert analysis_main([str(out)]) == 0
    assert (out / "capacity_curve.png").exists()
