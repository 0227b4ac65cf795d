"""Run one simulation in a fresh interpreter and get its JSON result back.

libsumo runs one simulation per process, and a fatal SUMO error can leave the process unusable,
so every run of a study gets its own interpreter. A subprocess (not multiprocessing) also works
from scripts without a ``__main__`` guard and inside daemonic Dask workers.

A child that calls :func:`exit_with_parent` ends itself when its parent dies (a killed sweep,
a Dask worker killed by its nanny or the OOM killer), so no orphan run keeps a core busy or
leaves its work folder behind.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time

from ..errors import VcTraciError

PARENT_PID_ENV = "VC_TRACI_PARENT_PID"


def run_json_child(module: str, args: list[str], what: str) -> dict:
    """``python -m module args...``; its last stdout line is JSON. Failures raise one line."""
    env = {**os.environ, PARENT_PID_ENV: str(os.getpid())}
    proc = subprocess.run(
        [sys.executable, "-m", module, *args], capture_output=True, text=True, env=env
    )
    lines = proc.stdout.strip().splitlines()
    if proc.returncode != 0 or not lines:
        tail = (proc.stderr.strip().splitlines() or ["no output"])[-1]
        raise VcTraciError(f"{what} failed: {tail}")
    return json.loads(lines[-1])


def exit_with_parent(cleanup: str | None = None, poll_s: float = 0.2, grace_s: float = 3.0) -> None:
    """In a child of :func:`run_json_child` (call from the main thread): end this process once
    its parent is gone (this process re-parented), and remove ``cleanup``, the run's work folder,
    which the dead parent cannot remove.

    A daemon thread watches the parent; when it is gone, the thread sends this process SIGTERM,
    whose handler raises ``SystemExit(3)`` in the main thread, so the run stops writing and
    unwinds through its ``finally`` blocks (the caller's removes the folder). Should the run not
    end within ``grace_s``, the thread removes the folder and exits the process itself. Does
    nothing in a process not started by :func:`run_json_child`.
    """
    parent = os.environ.pop(PARENT_PID_ENV, None)
    if not parent:
        return
    parent_pid = int(parent)

    def stop(signum, frame):
        raise SystemExit(3)

    signal.signal(signal.SIGTERM, stop)

    def watch():
        while os.getppid() == parent_pid:
            time.sleep(poll_s)
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(grace_s)
        if cleanup:
            shutil.rmtree(cleanup, ignore_errors=True)
        os._exit(3)

    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()
