"""compare on a short saturated metro_line, and analysis regenerating its figures."""

import pandas as pd

from analysis.__main__ import main as analysis_main
from vc_traci.config import load_scenario
from vc_traci.studies.capacity import compare, ratio_table, write_saturated_scenario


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
    )
    sat = load_scenario(folder)
    assert len(sat.convoys) == 5 and all(len(c) == 4 for c in sat.convoys)
    assert all(sat.vehicles[v].depart == 0.0 for c in sat.convoys for v in c)
    assert sat.delays and all(d.tau_s == 0.4 for d in sat.delays)
    fb = load_scenario(write_saturated_scenario(s, tmp_path / "fb", "fixed_block", 2))
    assert len(fb.vehicles) == 6


def test_compare_writes_table_and_figures(metro_copy, tmp_path):
    out = tmp_path / "cmp"
    table = compare(
        metro_copy,
        out,
        n_convoys=4,
        duration_s=400.0,
        policies=("convoy", "sequential"),
        progress=False,
    )
    assert set(table["mode"]) == {
        "fixed_block",
        "moving_block",
        "virtual_coupling",
        "virtual_coupling_sequential",
    }
    csv = pd.read_csv(out / "comparison.csv")
    assert {"mode", "station", "trains_per_h", "min_headway_s", "mean_headway_s"} <= set(csv)
    assert "/fixed" in ratio_table(table)
    for name in (
        "throughput.png",
        "train_graph_fixed_block.png",
        "train_graph_virtual_coupling.png",
    ):
        assert (out / name).read_bytes()[:4] == b"\x89PNG"
    for mode in table["mode"].unique():
        summary = (out / mode / "summary.json").read_text()
        assert '"collisions": 0' in summary
    (out / "throughput.png").unlink()
    assert analysis_main([str(out)]) == 0
    assert (out / "throughput.png").exists()


def test_saturated_scenario_keeps_every_controller_parameter(metro_copy, tmp_path):
    s = load_scenario(metro_copy)
    sat = load_scenario(write_saturated_scenario(s, tmp_path / "sat", "virtual_coupling", 2))
    assert sat.controller == s.controller
    assert sat.step_length_s == s.step_length_s and sat.train == s.train
