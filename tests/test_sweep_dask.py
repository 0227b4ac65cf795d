"""A sweep on a real Dask cluster (two worker processes) survives a worker killed mid-run:
every run ends up in results.csv exactly once, and the killed worker's run child does not
outlive it."""

import json
import os
import signal
import threading
import time
from pathlib import Path

import dask
import psutil
import pytest
from conftest import orphan_exit_code
from dask.distributed import Client, LocalCluster

from vc_traci.studies import isolation, sweep

SPEC = """scenario = "{scenario}"
duration_s = 900.0
n_convoys = 3
warmup_s = 0.0
theory = false
[grid]
mode = ["fixed_block", "virtual_coupling"]
convoy_size = [1, 2, 3]
"""


def longest_run_child(pid: int) -> psutil.Process | None:
    """The run child (python -m vc_traci.studies.sweep) of worker ``pid`` on the grid's longest
    point (VC, convoys of 3), found by what it runs, not by its age; or None."""
    try:
        kids = psutil.Process(pid).children()
    except psutil.NoSuchProcess:
        return None
    for k in kids:
        try:
            cmd = k.cmdline()
            if "vc_traci.studies.sweep" not in cmd or not running(k):
                continue
            point = json.loads(cmd[-2])
        except (psutil.NoSuchProcess, IndexError, ValueError):
            continue
        if point["mode"] == "virtual_coupling" and point["convoy_size"] == 3:
            return k
    return None


def running(proc: psutil.Process) -> bool:
    """Still running: a zombie has ended (the orphan's new parent reaps it in its own time)."""
    try:
        return proc.status() != psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return False


@pytest.mark.parametrize(
    "allowed_failures",
    [
        pytest.param(3, id="dask-reschedules"),  # Dask's default: the task goes to another worker
        pytest.param(0, id="sweep-resubmits"),  # KilledWorker at once: run_sweep submits again
    ],
)
def test_dask_sweep_survives_a_killed_worker(tmp_path, metro_copy, allowed_failures):
    spec_path = tmp_path / "spec.toml"
    spec_path.write_text(SPEC.format(scenario=metro_copy))
    ids = sorted(p["run_id"] for p in sweep.grid_points(sweep.load_spec(spec_path)))
    out = tmp_path / "dask"
    csv_path = out / "results.csv"
    t0 = time.perf_counter()
    with (
        dask.config.set({"distributed.scheduler.allowed-failures": allowed_failures}),
        LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        Client(cluster) as client,
    ):
        result, errors = {}, []

        def target():
            try:
                result.update(
                    sweep.run_sweep(
                        spec_path, out, scheduler=cluster.scheduler_address, progress=False
                    )
                )
            except BaseException as err:  # re-raised below, in the test's thread
                errors.append(err)

        thread = threading.Thread(target=target)
        thread.start()
        # Wait for the longest run to start; freeze it, kill its worker, let it go on: with its
        # parent gone it must end itself (exit code 3) instead of running to its end (0).
        pids = client.run(os.getpid)
        victim = child = None
        deadline = time.monotonic() + 300  # a hang guard, not a measurement
        while time.monotonic() < deadline and thread.is_alive():
            found = {pid: longest_run_child(pid) for pid in pids.values()}
            found = {pid: k for pid, k in found.items() if k is not None}
            if found:
                victim, child = next(iter(found.items()))
                try:
                    work_dir = Path(child.cmdline()[-1])
                except psutil.NoSuchProcess:  # it ended between the look and now
                    victim = child = None
                    continue
                break
            time.sleep(0.02)
        assert victim is not None, "the longest run was not seen running"
        rows_at_kill = len(sweep.read_results(csv_path))
        code = orphan_exit_code(child, lambda: os.kill(victim, signal.SIGKILL))
        assert code == isolation.EXIT_PARENT_GONE, f"the orphaned run child exited with {code}"
        assert not work_dir.exists(), "a killed run left its work folder"
        thread.join(timeout=600)  # a hang guard
        assert not thread.is_alive(), "sweep did not finish"
    if errors:
        raise errors[0]
    elapsed = time.perf_counter() - t0
    rows = sweep.read_results(csv_path)
    assert sorted(r["run_id"] for r in rows) == ids  # every run exactly once
    assert result["failed"] == [] and result["ran"] == len(ids)
    if allowed_failures == 0:
        assert result["resubmitted"] >= 1  # the killed worker's run(s), lost and redone
    for row in rows:
        assert row["collisions"] == "0" and float(row["trains_per_h"]) > 0
        assert float(row["trains_per_h"]) > 0
    print(
        f"\n[{allowed_failures=}] {elapsed:.1f} s; {rows_at_kill} row(s) when worker pid "
        f"{victim} was killed; its run child ended itself (exit {code}); resubmitted: "
        f"{result['resubmitted']}; rows: {len(rows)}"
    )
    # A second call skips everything: nothing is lost or doubled on resume either.
    again = sweep.run_sweep(spec_path, out, scheduler=None, progress=False)
    assert (again["skipped"], again["ran"]) == (len(ids), 0)
