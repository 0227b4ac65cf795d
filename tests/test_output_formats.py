"""A run's tables in both output formats (vc.toml's ``output_format``, ``run --format``):
parquet (the default, values as computed) and CSV (rounded to physical precision, or not with
``round_csv=False``) hold the same tables, and one reader (:func:`vc_traci.outputs.read_table`)
reads either. Real SUMO runs of metro_line_one_way (libsumo)."""

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from vc_traci.cli import main
from vc_traci.config import load_scenario
from vc_traci.outputs import (
    BOOL_COLUMNS,
    DECIMALS,
    TABLES,
    TEXT_COLUMNS,
    find_table,
    part_files,
    read_table,
    rounded,
)
from vc_traci.studies.compare import measure
from vc_traci.sumo import streams
from vc_traci.sumo.runner import run_scenario

ROOT = Path(__file__).resolve().parents[1]
METRO = ROOT / "sumo_scenarios" / "metro_line_one_way"
END_S = 600.0
# What differs between two runs of one scenario: timing.
TIMING = {"wall_s", "realtime_factor", "perf"}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """metro_line_one_way for 600 s, written as parquet, as rounded CSV and as unrounded CSV."""
    root = tmp_path_factory.mktemp("formats")
    scenario = replace(load_scenario(METRO), end_s=END_S)
    out = {}
    for name, fmt, round_csv in (
        ("parquet", "parquet", True),
        ("csv", "csv", True),
        ("csv_full", "csv", False),
    ):
        result = run_scenario(
            scenario, root / name, progress=False, output_format=fmt, round_csv=round_csv
        )
        out[name] = (root / name, result.summary)
    return out


def _tables(folder: Path) -> dict[str, pd.DataFrame]:
    return {t: read_table(folder, t) for t in TABLES}


def test_each_format_writes_one_file_per_table(runs):
    for name, ext in (("parquet", "parquet"), ("csv", "csv")):
        folder = runs[name][0]
        for t in TABLES:
            assert (folder / f"{t}.{ext}").is_file(), (name, t)
            assert find_table(folder, t, partial=True) is None  # the partial files are gone
        other = "csv" if ext == "parquet" else "parquet"
        assert not list(folder.glob(f"*.{other}"))
    traj = pq.ParquetFile(runs["parquet"][0] / "trajectory.parquet")
    assert traj.metadata.num_row_groups == 1  # the streamed parts merged into one row group
    types = {f.name: f.type for f in traj.schema_arrow}
    assert types["train"] == pa.string() and types["edge"] == pa.string()
    assert types["delayed"] == pa.bool_() and types["feasible"] == pa.bool_()
    assert types["time"] == types["position"] == pa.float64()


def test_parquet_equals_rounded_csv_within_the_rounding(runs):
    parquet, csv = _tables(runs["parquet"][0]), _tables(runs["csv"][0])
    for t in TABLES:
        p, c = parquet[t], csv[t]
        assert list(p.columns) == list(c.columns) and len(p) == len(c), t
        if not len(p):
            continue
        for col in p.columns:
            if col in TEXT_COLUMNS or col in BOOL_COLUMNS:
                assert p[col].dtype == c[col].dtype, (t, col)
                assert p[col].equals(c[col]), (t, col)
                continue
            half = 0.5 * 10.0 ** -DECIMALS[col] if col in DECIMALS else 0.0
            diff = np.abs(p[col].to_numpy() - c[col].to_numpy())
            assert (np.isnan(p[col]) == np.isnan(c[col])).all(), (t, col)
            assert np.nanmax(diff, initial=0.0) <= half * (1 + 1e-9) + 1e-9, (t, col)
        # ... and the CSV's values are exactly the parquet values rounded.
        pd.testing.assert_frame_equal(rounded(p), c, check_exact=True)
    assert len(parquet["trajectory"]) > 2000 and len(parquet["passes"]) > 20


def test_parquet_equals_unrounded_csv_exactly(runs):
    parquet, csv = _tables(runs["parquet"][0]), _tables(runs["csv_full"][0])
    for t in TABLES:
        p, c = parquet[t], csv[t]
        # An empty CSV (header only) has no dtypes to read back; parquet keeps its schema.
        pd.testing.assert_frame_equal(p, c, check_exact=True, check_dtype=len(p) > 0)


def test_results_do_not_depend_on_the_format(runs):
    """summary.json (margins, trains/h, ...) is the same, and so are a study's station rates
    measured from each folder's passes (compare, sweep)."""
    summaries = {
        name: {k: v for k, v in s.items() if k not in TIMING} for name, (_, s) in runs.items()
    }
    assert summaries["parquet"] == summaries["csv"] == summaries["csv_full"]
    assert summaries["parquet"]["line_capacity"]["trains_per_h"] > 0
    measured = {name: measure(folder, "virtual_coupling", 2) for name, (folder, _) in runs.items()}
    assert measured["parquet"][:3] == measured["csv"][:3] == measured["csv_full"][:3]


def test_format_from_vc_toml_and_the_command_line(metro_copy, tmp_path, capsys):
    toml = metro_copy / "vc.toml"
    toml.write_text('output_format = "csv"\n' + toml.read_text())  # top level: first
    out = tmp_path / "out"
    args = ["run", str(metro_copy), "--out", str(out), "--end", "30", "--no-plots"]
    assert main([*args, "--no-progress"]) == 0
    assert (out / "trajectory.csv").is_file() and (out / "passes.csv").is_file()
    assert not list(out.glob("*.parquet"))
    # --format overrides vc.toml; the other format's tables of the earlier run are removed.
    assert main([*args, "--no-progress", "--format", "parquet"]) == 0
    assert {p.name for p in out.glob("*.parquet")} == {f"{t}.parquet" for t in TABLES}
    assert not list(out.glob("*.csv"))
    summary = json.loads((out / "summary.json").read_text())
    assert len(read_table(out, "trajectory")) > 0 and summary["sim_s"] == pytest.approx(30.0)
    capsys.readouterr()
    # An unknown format: one line naming the file and the field, exit 2.
    toml.write_text(toml.read_text().replace('output_format = "csv"', 'output_format = "xlsx"'))
    assert main([*args, "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == (
        f"error: {toml}: output_format: must be one of ('parquet', 'csv'), got 'xlsx'"
    ), err
    with pytest.raises(SystemExit) as exc:
        main([*args, "--format", "xlsx"])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--format" in err and "xlsx" in err, err


def test_parquet_stream_parts_merge_in_order(tmp_path, monkeypatch):
    """Each block is one part file (the first holds only the schema); the merged file holds
    every row in order, in row groups of about ROW_GROUP_ROWS; an empty stream gives an empty
    table with its schema."""
    monkeypatch.setattr(streams, "ROW_GROUP_ROWS", 25)
    columns = ["time", "train", "speed", "delayed"]
    s = streams.ParquetStream(tmp_path / "t.partial", columns)
    blocks = [
        pd.DataFrame(
            {
                "time": np.arange(10.0) + 10 * k,
                "train": [f"0{i}" for i in range(10)],
                "speed": np.linspace(0, 1, 10) / 3,
                "delayed": np.arange(10) % 2 == 0,
            }
        )
        for k in range(7)
    ]
    for b in blocks:
        s.write(b)
    assert len(part_files(s.path)) == 8 and s.rows == 70
    whole = pd.concat(blocks, ignore_index=True)
    pd.testing.assert_frame_equal(pd.read_parquet(s.path), whole, check_dtype=False)
    s.finalize(tmp_path / "t.parquet")
    assert not s.path.exists()
    meta = pq.ParquetFile(tmp_path / "t.parquet").metadata
    assert [meta.row_group(i).num_rows for i in range(meta.num_row_groups)] == [30, 30, 10]
    back = pd.read_parquet(tmp_path / "t.parquet")
    pd.testing.assert_frame_equal(back, whole, check_dtype=False, check_exact=True)
    assert back["train"].iloc[0] == "00" and back["delayed"].dtype == bool
    empty = streams.ParquetStream(tmp_path / "e.partial", columns)
    empty.finalize(tmp_path / "e.parquet")
    e = pd.read_parquet(tmp_path / "e.parquet")
    assert list(e.columns) == columns and len(e) == 0 and e["time"].dtype == np.float64


def test_study_runs_keep_the_scenarios_format(tmp_path):
    """compare and sweep write a scenario per run: it keeps the base scenario's format."""
    from vc_traci.studies.capacity import write_saturated_scenario

    scenario = replace(load_scenario(METRO), output_format="csv")
    folder = write_saturated_scenario(scenario, tmp_path / "s", "fixed_block", 2, duration_s=600.0)
    assert load_scenario(folder).output_format == "csv"
