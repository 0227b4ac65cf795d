"""Time the streamed trajectory in both output formats on a synthetic large run.

    PYTHONPATH=. python tools/bench_outputs.py [--trains 3000] [--seconds 600] [--block ROWS]

A run of ``--trains`` trains sampled once a second for ``--seconds`` s (3,000 x 600 = 1.8 M
rows), streamed in blocks of ``--block`` rows (what the recorder flushes at once: every 2 s of
wall time or 200,000 rows), through the same stream classes a run uses
(:class:`vc_traci.sumo.streams.PartialOutputs`); then the final file, and pandas reading it
back. Prints one line per format and phase (seconds, file size).
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

from vc_traci.outputs import SUMO_TRAJECTORY_COLUMNS, read_table, rounded
from vc_traci.sumo.recorder import RunRecorder
from vc_traci.sumo.streams import PartialOutputs


def samples(n_trains: int, seconds: int, seed: int = 0):
    """One sample per second of every train, as RunRecorder._sample builds them."""
    rng = np.random.default_rng(seed)
    trains = [f"c{i // 3:04d}.{i % 3}" for i in range(n_trains)]
    edges = np.array([f"e{k:02d}_S{k // 2:02d}" for k in range(60)], dtype=object)
    follower = np.arange(n_trains) % 3 > 0
    position = rng.uniform(0, 2000, n_trains)
    for t in range(seconds):
        speed = rng.uniform(0, 30, n_trains)
        position = position + speed
        nan = np.where(follower, 0.0, np.nan)
        yield {
            "time": np.full(n_trains, float(t) + 0.1),
            "train": list(trains),
            "position": position.copy(),
            "speed": speed,
            "acceleration": rng.normal(0, 0.5, n_trains),
            "force": rng.normal(0, 2e5, n_trains),
            "force_ref": rng.normal(0, 2e5, n_trains) + nan,
            "gap": rng.uniform(10, 500, n_trains) + nan,
            "safe_gap": rng.uniform(10, 300, n_trains) + nan,
            "pred_position_rx": position + 100.0 + nan,
            "pred_speed_rx": speed + nan,
            "pred_accel_rx": rng.normal(0, 0.5, n_trains) + nan,
            "delayed": rng.random(n_trains) < 0.01,
            "feasible": np.ones(n_trains, bool),
            "edge": list(edges[rng.integers(0, 60, n_trains)]),
            "lane_pos": rng.uniform(0, 500, n_trains),
        }


def bench(fmt: str, out: Path, n_trains: int, seconds: int, block: int) -> dict:
    tidy = rounded if fmt == "csv" else None
    out.mkdir(parents=True)
    t0 = time.perf_counter()
    stream = PartialOutputs(out, {}, tidy, fmt)
    frame_s = write_s = 0.0
    buffered, rows = [], 0
    for s in samples(n_trains, seconds):
        buffered.append(s)
        rows += n_trains
        if rows >= block:
            a = time.perf_counter()
            frame = RunRecorder._frame(buffered)
            b = time.perf_counter()
            stream.write(frame, [], [])
            write_s += time.perf_counter() - b
            frame_s += b - a
            buffered, rows = [], 0
    if buffered:
        frame = RunRecorder._frame(buffered)
        b = time.perf_counter()
        stream.write(frame, [], [])
        write_s += time.perf_counter() - b
    partial_rows = len(read_table(out, "trajectory", partial=True))
    a = time.perf_counter()
    final = stream.finalize_trajectory()
    finalize_s = time.perf_counter() - a
    stream.remove()
    total_s = time.perf_counter() - t0
    a = time.perf_counter()
    back = read_table(out, "trajectory")
    read_s = time.perf_counter() - a
    a = time.perf_counter()
    read_table(out, "trajectory", ["time", "train", "position"])
    read3_s = time.perf_counter() - a
    assert len(back) == partial_rows == n_trains * seconds
    assert list(back.columns) == SUMO_TRAJECTORY_COLUMNS
    return {
        "format": fmt,
        "rows": len(back),
        "frames_s": frame_s,
        "stream_write_s": write_s,
        "finalize_s": finalize_s,
        "total_s": total_s,
        "size_mb": final.stat().st_size / 1e6,
        "read_s": read_s,
        "read_3_columns_s": read3_s,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trains", type=int, default=3000)
    parser.add_argument("--seconds", type=int, default=600)
    parser.add_argument("--block", type=int, default=200_000, help="rows per streamed block")
    args = parser.parse_args()
    root = Path(tempfile.mkdtemp(prefix="bench-outputs-"))
    try:
        for fmt in ("csv", "parquet"):
            r = bench(fmt, root / fmt, args.trains, args.seconds, args.block)
            print(
                f"{r['format']:8} {r['rows']:,} rows in blocks of {args.block:,}: "
                f"stream writes {r['stream_write_s']:.2f} s, finalize {r['finalize_s']:.2f} s "
                f"(frames {r['frames_s']:.2f} s, whole {r['total_s']:.2f} s), "
                f"{r['size_mb']:.1f} MB; pandas read {r['read_s']:.2f} s, "
                f"3 columns {r['read_3_columns_s']:.2f} s"
            )
    finally:
        shutil.rmtree(root)


if __name__ == "__main__":
    main()
