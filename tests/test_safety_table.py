"""safety-table (standalone rows) and the discrete formulation's guarantee at each step length."""

import pandas as pd

from vc_traci.cli import main


def test_safety_table_standalone_rows(tmp_path, capsys):
    assert main(["safety-table", "--out", str(tmp_path), "--no-sumo", "--no-progress"]) == 0
    table = pd.read_csv(tmp_path / "safety.csv")
    assert list(table.columns)[:5] == [
        "scenario",
        "dt",
        "formulation",
        "min_rbd_margin_m",
        "collisions",
    ]
    assert set(table["dt"]) == {0.02, 0.1, 0.2}
    assert set(table["scenario"]) == {"paper_nominal", "paper_delay"}
    non_paper = table[~table["formulation"].str.contains("paper")]
    assert len(non_paper) == 6 and (non_paper["min_rbd_margin_m"] >= -0.01).all()
    assert (table["collisions"] == 0).all()
    # The paper's formulation, measured: it does violate the RBD at a step (docs/safety.md).
    paper = table[table["formulation"] == "paper"]
    assert (paper["min_rbd_margin_m"] < -0.5).all()
    faults = pd.read_csv(tmp_path / "faults.csv")
    assert set(faults["fault"]) >= {
        "several_delays",
        "random_delays",
        "packet_loss_20pct",
        "long_delay_3s",
    }
    assert (faults["collisions"] == 0).all() and (faults["min_rbd_margin_m"] >= -0.01).all()
