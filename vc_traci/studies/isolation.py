"""Run one simulation in a fresh interpreter and get its JSON result back.

libsumo runs one simulation per process, and a fatal SUMO error can leave the process unusable,
so every run of a study gets its own interpreter. A subprocess (not multiprocessing) also works
from scripts without a ``__main__`` guard and inside daemonic Dask workers.

A child that calls :func:`exit_with_parent` ends itself when its parent dies (a killed sweep,
a Dask worker killed by its nanny or the OOM killer), so no orphan run keeps a core busy or
leaves its work folder behind. The parent hands the child the read end of a pipe (the
*lifeline*) and keeps the write end open while it waits; the kernel closes that end when the
parent dies, however it dies, and the child's blocking read returns at once. Nothing is polled,
so how soon the child notices does not depend on a clock or on the machine's speed.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import stat
import subprocess
import sys
import threading
import time

from ..errors import VcTraciError

LIFELINE_ENV = "VC_TRACI_LIFELINE_FD"
EXIT_PARENT_GONE = 3  # a run child's exit code when it ended because its parent died


def run_json_child(module: str, args: list[str], what: str) -> dict:
    """``python -m module args...``; its last stdout line is JSON. Failures raise one line."""
    read_fd, write_fd = os.pipe()
    try:
        env = {**os.environ, LIFELINE_ENV: str(read_fd)}
        proc = subprocess.run(
            [sys.executable, "-m", module, *args],
            capture_output=True,
            text=True,
            env=env,
            pass_fds=(read_fd,),
        )
    finally:
        os.close(read_fd)
        os.close(write_fd)  # only now: the child sees EOF on its lifeline if this process dies
    lines = proc.stdout.strip().splitlines()
    if proc.returncode != 0 or not lines:
        tail = (proc.stderr.strip().splitlines() or ["no output"])[-1]
        raise VcTraciError(f"{what} failed: {tail}")
    return json.loads(lines[-1])


def exit_with_parent(cleanup: str | None = None, grace_s: float = 3.0) -> None:
    """In a child of :func:`run_json_child` (call from the main thread): end this process once
    its parent is gone, and remove ``cleanup``, the run's work folder, which the dead parent
    cannot remove.

    A daemon thread blocks on the lifeline; when it returns (the parent died), the thread sends
    this process SIGTERM, whose handler raises ``SystemExit(3)`` in the main thread, so the run
    stops writing and unwinds through its ``finally`` blocks (the caller's removes the folder).
    Should the run not end within ``grace_s``, the thread removes the folder and exits the
    process itself (code 3). Does nothing in a process not started by :func:`run_json_child`.
    """
    given = os.environ.pop(LIFELINE_ENV, None)
    if not given or not given.isdigit():
        return
    lifeline = int(given)
    try:  # the read end of the parent's pipe; one inherited from further up is not open here
        if not stat.S_ISFIFO(os.fstat(lifeline).st_mode):
            return
    except OSError:
        return

    def stop(signum, frame):
        raise SystemExit(EXIT_PARENT_GONE)

    signal.signal(signal.SIGTERM, stop)

    def watch():
        try:
            while os.read(lifeline, 1):  # the parent never writes: only EOF returns
                pass
        except OSError:
            pass
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(grace_s)
        if cleanup:
            shutil.rmtree(cleanup, ignore_errors=True)
        os._exit(EXIT_PARENT_GONE)

    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()
