"""Sweep spec validation and resume: finished runs are never repeated."""

import csv

import pytest

from vc_traci.errors import ConfigError
from vc_traci.studies import sweep

SPEC = """scenario = "{scenario}"
duration_s = 300.0
n_convoys = 3
[grid]
convoy_size = [2, 3]
"""


def write_spec(tmp_path, scenario, text=SPEC):
    p = tmp_path / "spec.toml"
    p.write_text(text.format(scenario=scenario))
    return p


def test_spec_errors_name_the_field(tmp_path, metro_copy):
    with pytest.raises(ConfigError, match=r"spec\.toml: grid\.speed: unknown parameter"):
        sweep.load_spec(write_spec(tmp_path, metro_copy, SPEC + "speed = [1]\n"))
    with pytest.raises(ConfigError, match=r"grid\.convoy_size: must be a non-empty list"):
        sweep.load_spec(write_spec(tmp_path, metro_copy, SPEC.replace("[2, 3]", "[]")))
    with pytest.raises(ConfigError, match=r"scenario: no such folder"):
        sweep.load_spec(write_spec(tmp_path, tmp_path / "none"))


def test_grid_points_have_stable_ids(tmp_path, metro_copy):
    spec = sweep.load_spec(write_spec(tmp_path, metro_copy))
    a, b = sweep.grid_points(spec), sweep.grid_points(spec)
    assert len(a) == 2 and [p["run_id"] for p in a] == [p["run_id"] for p in b]
    assert len({p["run_id"] for p in a}) == 2


def test_results_file_drops_a_torn_last_line(tmp_path):
    path = tmp_path / "results.csv"
    path.write_text("run_id,x\nabc,1\ndef,2\ngh")  # killed while appending the third row
    rf = sweep.ResultsFile(path, ["run_id", "x"])
    rf.append({"run_id": "zzz", "x": 3})
    rows = list(csv.DictReader(path.open()))
    assert [r["run_id"] for r in rows] == ["abc", "def", "zzz"]


def test_resume_skips_finished_runs(tmp_path, metro_copy):
    spec_path = write_spec(tmp_path, metro_copy)
    out = tmp_path / "sweep"
    first = sweep.grid_points(sweep.load_spec(spec_path))[0]
    # A sweep killed after its first run: that row is in results.csv.
    params = ["run_id", "mode", "duration_s", "n_convoys", "convoy_size"]
    rf = sweep.ResultsFile(out / "results.csv", params + sweep.METRICS)
    rf.append({**{k: first[k] for k in params}, "trains_per_h": -1.0})
    r = sweep.run_sweep(spec_path, out, workers=1, progress=False)
    assert (r["runs"], r["skipped"], r["ran"], r["failed"]) == (2, 1, 1, [])
    rows = sweep.read_results(out / "results.csv")
    assert len(rows) == 2
    assert [r["trains_per_h"] for r in rows if r["run_id"] == first["run_id"]] == ["-1.0"]
    new = [r for r in rows if r["run_id"] != first["run_id"]][0]
    assert float(new["trains_per_h"]) > 0 and new["collisions"] == "0"
    again = sweep.run_sweep(spec_path, out, workers=1, progress=False)
    assert (again["skipped"], again["ran"]) == (2, 0)


def test_sweep_on_a_dask_cluster(tmp_path, metro_copy):
    """Runs go to a Dask scheduler (optional extra; skipped without dask.distributed)."""
    distributed = pytest.importorskip("dask.distributed")
    spec_path = write_spec(tmp_path, metro_copy)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        r = sweep.run_sweep(
            spec_path, tmp_path / "dask", scheduler=cluster.scheduler_address, progress=False
        )
    assert (r["ran"], r["failed"]) == (2, [])
    assert len(sweep.read_results(tmp_path / "dask" / "results.csv")) == 2


@pytest.mark.parametrize(
    "text, message",
    [
        (SPEC + "signalling = ['moving_block']\n", None),  # documented: must be accepted
        (SPEC.replace("[2, 3]", "[2.5]"), r"grid\.convoy_size\[0\]: must be an integer"),
        (SPEC.replace("[2, 3]", "[1]"), r"grid\.convoy_size\[0\]: must be >= 2"),
        (SPEC + "station_policy = ['nope']\n", r"grid\.station_policy\[0\]: must be one of"),
        (SPEC + "tau_s = [nan]\n", r"grid\.tau_s\[0\]: must be a finite number, got nan"),
        (SPEC.replace("n_convoys = 3", "n_convoys = 2.5"), r"n_convoys: must be an integer"),
        (SPEC.replace("300.0", "1e9"), r"duration_s: must be <= 1e\+06"),
        (SPEC.replace("[2, 3]", "[2, 2]"), r"grid\.convoy_size: has a value twice"),
        (SPEC.replace("[grid]\nconvoy_size = [2, 3]\n", "grid = 5\n"), r"grid: must be a table"),
    ],
)
def test_spec_is_strict(tmp_path, metro_copy, text, message):
    path = write_spec(tmp_path, metro_copy, text)
    if message is None:
        assert sweep.load_spec(path)["grid"]["signalling"] == ["moving_block"]
    else:
        with pytest.raises(ConfigError, match=message):
            sweep.load_spec(path)
