"""The tables of a run streamed to disk while it runs, so that the trajectory is not kept in
memory and a run that is stopped or killed keeps what it had; and the final tables.

Two formats (vc.toml's ``output_format``, ``run --format``; :mod:`vc_traci.outputs`):

- ``parquet`` (the default): ``<table>.partial/``, a folder of part files. ``part-000000.parquet``
  holds no rows (the schema, at once), then every block is one more part. A part is written under
  a temporary name beginning with "." and renamed when it is complete, so a killed writer leaves
  only whole parts, which ``pandas.read_parquet(folder)`` reads (pyarrow skips names beginning
  with "." or "_"). At the end the parts are merged into one ``<table>.parquet`` (written
  atomically, in row groups of ``ROW_GROUP_ROWS``). Values are written as computed (floats at
  full precision).
- ``csv``: ``<table>.partial.csv``, the header at once, then each block as whole lines in one
  write, flushed to the OS; the trajectory is renamed to ``trajectory.csv`` at the end. Values
  are rounded to their physical precision (:func:`vc_traci.outputs.rounded`) unless the run
  says otherwise.

Blocks are appended every ``FLUSH_EVERY_S`` of wall time or ``FLUSH_MAX_ROWS`` buffered
trajectory rows, whichever comes first (:class:`vc_traci.sumo.recorder.RunRecorder`).
"""

from __future__ import annotations

import os
import shutil
import time
from pathlib import Path

import pandas as pd

from analysis.metrics import (
    HEADWAY_COLUMNS,
    STATION_COLUMNS,
    headway_kind,
    with_convoy_and_dwell,
)

from .. import atomic, outputs
from ..outputs import SUMO_TRAJECTORY_COLUMNS

FLUSH_EVERY_S = 2.0  # wall time between appends to the partial files
FLUSH_MAX_ROWS = 200_000  # ... or this many trajectory rows buffered, whichever comes first
ROW_GROUP_ROWS = 1 << 18  # rows per row group of a merged parquet table (at least; ~30 MB)
PARQUET_COMPRESSION = "zstd"
STOP_COLUMNS = ["station", "train", "arrival", "departure"]
PASS_COLUMNS = ["station", "train", "time"]
STREAMED = ("trajectory", "stations", "passes", "headways")  # the tables streamed during a run


def _as_is(frame: pd.DataFrame) -> pd.DataFrame:
    return frame


class CsvStream:
    """A CSV file written row block by row block: the header at once, then each block as whole
    lines in one write, flushed to the OS (a killed writer leaves every block before the last
    whole; :func:`vc_traci.outputs.read_csv_whole_lines` also drops a torn last line)."""

    def __init__(self, path: Path, columns: list[str], tidy=None):
        self.path, self.columns = Path(path), list(columns)
        self.tidy = tidy or _as_is
        self.rows = 0
        self._fh = open(self.path, "w", encoding="utf-8", newline="")  # noqa: SIM115
        self._fh.write(pd.DataFrame(columns=self.columns).to_csv(index=False))
        self._fh.flush()

    def write(self, frame: pd.DataFrame) -> None:
        if self._fh is None or not len(frame):
            return
        self._fh.write(self.tidy(frame[self.columns]).to_csv(index=False, header=False))
        self._fh.flush()
        self.rows += len(frame)

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None

    def finalize(self, final: Path) -> None:
        """The streamed file becomes ``final`` (one rename: atomic, no copy)."""
        self.close()
        os.replace(self.path, final)

    def remove(self) -> None:
        self.close()
        self.path.unlink(missing_ok=True)


class ParquetStream:
    """A parquet table written row block by row block into the folder ``path``: a part file
    per block (``part-000000.parquet`` first, with the schema and no rows), each complete on
    disk before it gets its name."""

    def __init__(self, path: Path, columns: list[str], tidy=None):
        self.path, self.columns = Path(path), list(columns)
        self.tidy = tidy or _as_is
        self.rows = 0
        self.parts = 0
        self.schema = outputs.arrow_schema(self.columns)
        _remove(self.path)
        self.path.mkdir(parents=True)
        self._open = True
        self._write_part(self.schema.empty_table())

    def write(self, frame: pd.DataFrame) -> None:
        if not self._open or not len(frame):
            return
        self._write_part(outputs.arrow_table(self.tidy(frame[self.columns]), self.schema))
        self.rows += len(frame)

    def _write_part(self, table) -> None:
        import pyarrow.parquet as pq

        name = f"{outputs.PART_PREFIX}{self.parts:06d}.parquet"
        tmp = self.path / f".{name}.tmp"
        pq.write_table(table, tmp, **parquet_options(self.schema))
        os.replace(tmp, self.path / name)
        self.parts += 1

    def close(self) -> None:
        self._open = False

    def finalize(self, final: Path) -> None:
        """The parts merged into one parquet file ``final`` (written atomically), in order,
        one row group of about ``ROW_GROUP_ROWS`` rows at a time: the table is never whole in
        memory."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        self.close()
        with (
            atomic.atomic_path(final) as tmp,
            pq.ParquetWriter(tmp, self.schema, **parquet_options(self.schema)) as writer,
        ):
            batch, rows = [], 0
            for part in outputs.part_files(self.path):
                table = pq.read_table(part, schema=self.schema)
                if table.num_rows:
                    batch.append(table)
                    rows += table.num_rows
                if rows >= ROW_GROUP_ROWS:
                    writer.write_table(pa.concat_tables(batch), row_group_size=rows)
                    batch, rows = [], 0
            if batch:
                writer.write_table(pa.concat_tables(batch), row_group_size=rows)
        self.remove()

    def remove(self) -> None:
        self.close()
        _remove(self.path)


def parquet_options(schema) -> dict:
    """How a table is written: zstd, dictionary encoding for the text columns only (tried on
    floats it costs 3 to 4 times the write time for about the same size on trajectories)."""
    import pyarrow as pa

    text = [f.name for f in schema if f.type == pa.string()]
    return {"compression": PARQUET_COMPRESSION, "use_dictionary": text}


def _remove(path: Path) -> None:
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path)
    else:
        path.unlink(missing_ok=True)


STREAM_CLASSES = {"parquet": ParquetStream, "csv": CsvStream}


class PartialOutputs:
    """The streamed outputs of a run in ``out_dir``, in ``output_format``: the trajectory (the
    columns of the final trajectory table), the stations (every stop as it ends, with its
    convoy and dwell), the passes and the headways (each pass's headway to the pass before it
    at its station, as it comes), named by :func:`vc_traci.outputs.partial_file`
    (``trajectory.partial/`` or ``trajectory.partial.csv``, ...)."""

    def __init__(
        self,
        out_dir: Path,
        convoy_of: dict[str, str],
        tidy=None,
        output_format: str = outputs.DEFAULT_FORMAT,
    ):
        self.out_dir = Path(out_dir)
        self.convoy_of = convoy_of
        self.output_format = output_format
        self.last_flush = time.monotonic()
        columns = {
            "trajectory": SUMO_TRAJECTORY_COLUMNS,
            "stations": STATION_COLUMNS,
            "passes": PASS_COLUMNS,
            "headways": HEADWAY_COLUMNS,
        }
        self._last_pass: dict[str, tuple[str, float]] = {}  # station -> (train, time)
        cls = STREAM_CLASSES[output_format]
        self.streams = {
            key: cls(self.out_dir / outputs.partial_file(key, output_format), columns[key], tidy)
            for key in STREAMED
        }

    def path(self, key: str) -> Path:
        return self.streams[key].path

    def due(self, buffered_rows: int) -> bool:
        return (
            buffered_rows >= FLUSH_MAX_ROWS or time.monotonic() - self.last_flush >= FLUSH_EVERY_S
        )

    def write(self, trajectory: pd.DataFrame | None, stops: list, passes: list) -> None:
        if trajectory is not None:
            self.streams["trajectory"].write(trajectory)
        if stops:
            df = pd.DataFrame(stops, columns=STOP_COLUMNS)
            self.streams["stations"].write(with_convoy_and_dwell(df, self.convoy_of))
        if passes:
            self.streams["passes"].write(pd.DataFrame(passes, columns=PASS_COLUMNS))
            self.streams["headways"].write(self._headways(passes))
        self.last_flush = time.monotonic()

    def _headways(self, passes: list) -> pd.DataFrame:
        """Headways of new passes. A pass is recorded at the step its front crossed the line,
        with a time within that step: every pass of a later block is later, so this is the
        headway table of all passes (by time instead of grouped by station)."""
        rows, of = [], self.convoy_of
        for station, tid, t in sorted(passes, key=lambda p: p[2]):
            last = self._last_pass.get(station)
            if last is not None:
                kind = headway_kind(of.get(tid, tid), of.get(last[0], last[0]))
                rows.append((station, tid, last[0], t - last[1], kind))
            self._last_pass[station] = (tid, t)
        return pd.DataFrame(rows, columns=HEADWAY_COLUMNS)

    def close(self) -> None:
        for stream in self.streams.values():
            stream.close()

    def files(self) -> list[str]:
        """The partial files there are (a parquet table's folder by its name)."""
        return [p.name for p in (s.path for s in self.streams.values()) if p.exists()]

    def finalize_trajectory(self, final: Path | None = None) -> Path:
        """The streamed trajectory becomes the final one, ``final`` (default:
        ``trajectory.parquet`` or ``trajectory.csv`` in ``out_dir``): a CSV by one rename, the
        parquet parts merged into one file. Returns its path."""
        if final is None:
            final = self.out_dir / outputs.table_file("trajectory", self.output_format)
        self.close()
        self.streams["trajectory"].finalize(final)
        return Path(final)

    def remove(self) -> None:
        for stream in self.streams.values():
            stream.remove()


def write_table(path: Path, frame: pd.DataFrame) -> None:
    """A final table, written atomically, in the format of its suffix (``.parquet`` or
    ``.csv``), as ``frame`` has it."""
    path = Path(path)
    if path.suffix == ".parquet":
        import pyarrow.parquet as pq

        table = outputs.arrow_table(frame)
        with atomic.atomic_path(path) as tmp:
            pq.write_table(table, tmp, **parquet_options(table.schema))
    else:
        atomic.write_csv(path, frame)


def remove_tables(out_dir: Path) -> None:
    """Every table a run writes, in either format, finished or partial: what an earlier run
    left in ``out_dir`` would be taken for this run's."""
    for table in outputs.TABLES:
        for fmt in outputs.OUTPUT_FORMATS:
            _remove(Path(out_dir) / outputs.table_file(table, fmt))
            _remove(Path(out_dir) / outputs.partial_file(table, fmt))
