"""The columns of the trajectory tables both simulators write (SI units), in one place, and
how a streamed (``*.partial.csv``) table is read back."""

from __future__ import annotations

import io
import os

# time [s], train id, position along the route [m], speed [m/s], acceleration [m/s^2],
# force u and reference u_ref [N], true gap d (4) and safe gap d* (5) [m], what the follower
# received (p, v, a of its predecessor), its stale-data decision, QP feasibility.
TRAJECTORY_COLUMNS = [
    "time",
    "train",
    "position",
    "speed",
    "acceleration",
    "force",
    "force_ref",
    "gap",
    "safe_gap",
    "pred_position_rx",
    "pred_speed_rx",
    "pred_accel_rx",
    "delayed",
    "feasible",
]
# SUMO runs add the edge and the position on it [m].
SUMO_TRAJECTORY_COLUMNS = TRAJECTORY_COLUMNS + ["edge", "lane_pos"]

# Decimals each output column is written with: its physical precision (SI units), so that CSVs
# carry no float noise (5751.500000000001, 1.31e-20). Times in ms, positions and gaps in mm,
# speeds and accelerations in 0.1 mm/s and 0.1 mm/s^2, forces in 0.1 N.
DECIMALS = {
    "time": 3,
    "position": 3,
    "speed": 4,
    "acceleration": 4,
    "force": 1,
    "force_ref": 1,
    "gap": 3,
    "safe_gap": 3,
    "pred_position_rx": 3,
    "pred_speed_rx": 4,
    "pred_accel_rx": 4,
    "lane_pos": 3,
    "arrival": 3,
    "departure": 3,
    "dwell": 3,
    "headway_s": 3,
}


def rounded(frame):
    """``frame`` with every known float column rounded to its :data:`DECIMALS` (a copy);
    -0.0 becomes 0.0."""
    out = frame.copy()
    for column, decimals in DECIMALS.items():
        if column in out.columns and out[column].dtype.kind == "f":
            out[column] = out[column].round(decimals) + 0.0
    return out


class _WholeLines(io.RawIOBase):
    """A file read only up to its last newline: a line torn by a killed writer is left out."""

    def __init__(self, path):
        self._fh = open(path, "rb")  # noqa: SIM115 (closed by close())
        size = os.fstat(self._fh.fileno()).st_size
        end, block = size, 1 << 16
        while end > 0:
            start = max(end - block, 0)
            self._fh.seek(start)
            chunk = self._fh.read(end - start)
            i = chunk.rfind(b"\n")
            if i >= 0:
                end = start + i + 1
                break
            end = start
        self._left = end
        self._fh.seek(0)

    def readable(self) -> bool:
        return True

    def readinto(self, buffer) -> int:
        n = min(len(buffer), self._left)
        if n <= 0:
            return 0
        got = self._fh.readinto(memoryview(buffer)[:n])
        self._left -= got
        return got

    def close(self) -> None:
        self._fh.close()
        super().close()


def read_csv_whole_lines(path, **kwargs):
    """``pandas.read_csv`` of a CSV that may still be written or whose writer was killed: only
    its whole lines (up to the last newline) are read, so a torn last line never becomes a
    row. An empty or header-less file gives an empty frame."""
    import pandas as pd

    with io.BufferedReader(_WholeLines(path)) as fh:
        try:
            return pd.read_csv(fh, **kwargs)
        except pd.errors.EmptyDataError:
            return pd.DataFrame()
