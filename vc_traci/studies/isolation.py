"""Run one simulation in a fresh interpreter and get its JSON result back.

libsumo runs one simulation per process, and a fatal SUMO error can leave the process unusable,
so every run of a study gets its own interpreter. A subprocess (not multiprocessing) also works
from scripts without a ``__main__`` guard and inside daemonic Dask workers.
"""

from __future__ import annotations

import json
import subprocess
import sys

from ..errors import VcTraciError


def run_json_child(module: str, args: list[str], what: str) -> dict:
    """``python -m module args...``; its last stdout line is JSON. Failures raise one line."""
    proc = subprocess.run([sys.executable, "-m", module, *args], capture_output=True, text=True)
    lines = proc.stdout.strip().splitlines()
    if proc.returncode != 0 or not lines:
        tail = (proc.stderr.strip().splitlines() or ["no output"])[-1]
        raise VcTraciError(f"{what} failed: {tail}")
    return json.loads(lines[-1])
