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
    assert "train/virtual_coupling/size2" in labels  # VC over fixed block: the folder of old
    assert "train/virtual_coupling_over_moving_block/size2" in labels
    assert labels.count("train/fixed_block/size1") == 1
    assert "train/fixed_block/size2" not in labels and "convoy/fixed_block/size2" in labels
    assert {j.policy for j in jobs if j.mode == "virtual_coupling" and j.platforms == "train"} == {
        "sequential"
    }


@pytest.fixture(scope="module")
def four_rows(tmp_path_factory):
    """One compare of both platform rules at the scenario's convoy size (3), VC over each
    block system (the default): 8 short runs, shared by the tests below."""
    import shutil

    from conftest import METRO

    root = tmp_path_factory.mktemp("compare")
    scenario = root / "metro_line_one_way"
    shutil.copytree(METRO, scenario)
    out = root / "cmp"
    table = compare(
        scenario, out, platforms=("train", "convoy"), min_passes=4, n_convoys=3, progress=False
    )
    return table, out


def test_compare_writes_tables_and_figures(four_rows, tmp_path):
    """The tables and figures of one compare; and (in the same test: one compare of 8 runs is
    the suite's longest) :func:`_vc_is_never_below_the_block_system_it_runs_on`."""
    table, out = four_rows
    _vc_is_never_below_the_block_system_it_runs_on(table)
    assert list(pd.read_csv(out / "comparison.csv").columns) == COMPARISON_COLUMNS
    assert len(table) == 2 * 4  # per platform rule: fb, mb, VC over each
    assert (table["passes"] >= 4).all() and (table["collisions"] == 0).all()
    assert table["theory_trains_per_h"].notna().all()
    assert (table["energy_kwh_per_train_km"] > 0).all()
    stations = pd.read_csv(out / "stations_by_mode.csv")
    assert set(stations["station"]) == {f"S{k:02d}" for k in range(1, 13)}
    text = ratio_table(table)
    assert "platforms = train" in text and "platforms = convoy" in text and "/block" in text
    for name in (
        "throughput_train.png",
        "throughput_convoy.png",
        "train_graph_convoy_virtual_coupling.png",
        "train_graph_train_virtual_coupling_over_moving_block.png",
    ):
        assert (out / name).read_bytes()[:4] == b"\x89PNG"
    (out / "throughput_train.png").unlink()
    assert analysis_main([str(out)]) == 0
    assert (out / "throughput_train.png").exists()
    # Several convoy sizes: the capacity curve (a copy of the tables with a second size).
    import shutil

    two = tmp_path / "two_sizes"
    two.mkdir()
    rows = pd.read_csv(out / "comparison.csv")
    vc = rows[rows["mode"] == "virtual_coupling"].assign(convoy_size=2)
    pd.concat([rows, vc]).to_csv(two / "comparison.csv", index=False)
    shutil.copy(out / "stations_by_mode.csv", two / "stations_by_mode.csv")
    assert analysis_main([str(two)]) == 0
    assert (two / "capacity_curve.png").read_bytes()[:4] == b"\x89PNG"
    assert set(pd.read_csv(two / "capacity_curve.csv")["convoy_size"]) == {2, 3}


def _vc_is_never_below_the_block_system_it_runs_on(table):
    """compare runs VC over fixed block and over moving block by default, four rows per
    platform rule. A follower can always keep the spacing of the block system its convoy runs
    on, so VC over a block system carries at least as many trains as that block system alone:
    a row below it means a rule of the model is wrong. Over moving block, on convoy-long
    platforms, VC carries more (the convoy dwells as one)."""
    keys = sorted(zip(table["platforms"], table["mode"], table["signalling"], strict=True))
    assert keys == sorted(
        (rule, mode, signalling)
        for rule in ("train", "convoy")
        for mode, signalling in [
            ("fixed_block", "fixed_block"),
            ("moving_block", "moving_block"),
            ("virtual_coupling", "fixed_block"),
            ("virtual_coupling", "moving_block"),
        ]
    )
    vc = table[table["mode"] == "virtual_coupling"]
    assert (vc["over_block_system"] >= 1.0).all(), vc[["platforms", "signalling", "trains_per_h"]]
    over_mb = vc[(vc["platforms"] == "convoy") & (vc["signalling"] == "moving_block")]
    assert float(over_mb["over_block_system"].iloc[0]) > 1.0
    blocks = table[table["mode"] != "virtual_coupling"]
    assert (blocks["over_block_system"] == 1.0).all()
    assert (table["sim_over_theory"].sub(1.0).abs() < 0.05).all()
