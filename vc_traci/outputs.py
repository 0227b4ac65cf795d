"""The columns of the trajectory tables both simulators write (SI units), in one place, the
files a ``run`` writes its tables to (parquet or CSV), and how any of them is read back:
:func:`read_table` reads a run's table in whichever format and state (finished or partial) the
folder holds it."""

from __future__ import annotations

import errno
import io
import os
from pathlib import Path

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

# The tables of a ``run`` folder, and the formats they are written in (vc.toml's
# ``output_format``, ``run --format``). A finished run has ``<table>.parquet`` or ``<table>.csv``;
# during a run (and after a kill) the streamed tables are ``<table>.partial/`` (a folder of
# parquet part files) or ``<table>.partial.csv``.
TABLES = ("trajectory", "stations", "headways", "passes", "couplings", "turnbacks")
OUTPUT_FORMATS = ("parquet", "csv")
DEFAULT_FORMAT = "parquet"
# Id columns are text ("01" is not the number 1), flags are booleans; the rest are floats.
TEXT_COLUMNS = frozenset(
    {
        "train",
        "edge",
        "station",
        "convoy",
        "predecessor",
        "kind",
        "event",
        "follower",
        "reason",
        "turnback",
    }  # fmt: skip
)
BOOL_COLUMNS = frozenset({"delayed", "feasible"})
PART_PREFIX = "part-"  # a partial folder's part files: part-000000.parquet, part-000001.parquet


def table_file(table: str, output_format: str) -> str:
    """The file name of a finished run's table: ``trajectory.parquet``, ``trajectory.csv``."""
    return f"{table}.{output_format}"


def partial_file(table: str, output_format: str) -> str:
    """The name a table is streamed to during a run: ``trajectory.partial`` (a folder of parquet
    part files) or ``trajectory.partial.csv``."""
    return f"{table}.partial" + (".csv" if output_format == "csv" else "")


def find_table(run_dir, table: str, partial: bool | None = None):
    """``(path, output_format, partial)`` of ``table`` in ``run_dir``, or None: the finished
    table (parquet, else CSV) unless ``partial`` is True, else the partial one (parquet, else
    CSV) unless ``partial`` is False."""
    run_dir = Path(run_dir)
    states = (False, True) if partial is None else (partial,)
    for state in states:
        for fmt in OUTPUT_FORMATS:
            path = run_dir / (partial_file(table, fmt) if state else table_file(table, fmt))
            folder = state and fmt == "parquet"  # a partial parquet table is a folder of parts
            if path.is_dir() if folder else path.is_file():
                return path, fmt, state
    return None


def read_table(run_dir, table: str, columns: list[str] | None = None, partial: bool | None = None):
    """A run's ``table`` (``trajectory``, ``stations``, ``headways``, ``passes`` or
    ``couplings``) as a pandas DataFrame, from whichever file ``run_dir`` holds
    (:func:`find_table`): ``<table>.parquet`` or ``<table>.csv`` of a finished run, else the
    ``<table>.partial/`` part files or ``<table>.partial.csv`` of a running, interrupted or
    killed one (read up to its last whole part or line). ``partial`` True or False reads only
    that state. Ids are strings and flags booleans in either format; ``columns`` selects
    columns. Raises FileNotFoundError when there is no such table."""
    found = find_table(run_dir, table, partial)
    if found is None:
        name = table_file(table, DEFAULT_FORMAT)
        raise FileNotFoundError(errno.ENOENT, f"no {table} table", str(Path(run_dir) / name))
    path, fmt, is_partial = found
    if fmt == "parquet":
        return read_parquet_parts(path, columns) if is_partial else _read_parquet(path, columns)
    text = dict.fromkeys(TEXT_COLUMNS, str)
    if is_partial:
        frame = read_csv_whole_lines(path, dtype=text)
        if columns is not None:
            missing = set(columns) - set(frame.columns)
            frame = frame.reindex(columns=columns) if missing else frame[columns]
        return frame
    import pandas as pd

    frame = pd.read_csv(path, usecols=columns, dtype=text)
    return frame if columns is None else frame[columns]  # in the order asked for, as parquet


def _read_parquet(path, columns):
    import pandas as pd

    return pd.read_parquet(path, columns=columns, engine="pyarrow")


def part_files(folder) -> list[Path]:
    """The whole part files of a partial folder, in the order they were written (a part being
    written has a temporary name beginning with ".")."""
    folder = Path(folder)
    parts = [
        p
        for p in folder.glob(f"{PART_PREFIX}*.parquet")
        if p.name[len(PART_PREFIX) : -len(".parquet")].isdigit()
    ]
    return sorted(parts, key=lambda p: int(p.name[len(PART_PREFIX) : -len(".parquet")]))


def read_parquet_parts(folder, columns: list[str] | None = None):
    """A streamed parquet table (``<table>.partial/``) as one DataFrame: its whole part files
    in order. ``pandas.read_parquet(folder)`` reads it too. A folder without a part gives an
    empty frame."""
    import pandas as pd
    import pyarrow as pa
    import pyarrow.parquet as pq

    tables = [pq.read_table(p, columns=columns) for p in part_files(folder)]
    if not tables:
        return pd.DataFrame(columns=columns) if columns else pd.DataFrame()
    return pa.concat_tables(tables).to_pandas()


def arrow_schema(columns, frame=None):
    """The parquet schema of a table with ``columns``: ids as strings, flags as booleans, and
    (by ``frame``'s values, if given) integers as int64, other text as strings, the rest as
    float64 (an empty column too)."""
    import pandas as pd
    import pyarrow as pa

    fields = []
    for c in columns:
        kind = "empty" if frame is None else pd.api.types.infer_dtype(frame[c], skipna=True)
        if c in TEXT_COLUMNS or (c not in BOOL_COLUMNS and kind == "string"):
            t = pa.string()
        elif c in BOOL_COLUMNS or kind == "boolean":
            t = pa.bool_()
        elif kind == "integer":
            t = pa.int64()
        else:
            t = pa.float64()
        fields.append(pa.field(c, t))
    return pa.schema(fields)


def arrow_table(frame, schema=None):
    """``frame`` as a pyarrow Table of :func:`arrow_schema` (its values as they are: floats at
    full precision, NaN as null)."""
    import pyarrow as pa

    if schema is None:
        schema = arrow_schema(list(frame.columns), frame)
    return pa.Table.from_pandas(frame, schema=schema, preserve_index=False)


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
