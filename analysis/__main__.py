"""``python -m analysis DIR``: draw the figures of a saved output folder.

Works on a ``run`` folder (the same figures ``run`` draws: train graph, RBD margin, station
throughput; for a run that was interrupted or killed, from its partial tables, read up to
their last whole part or line and titled "(partial)"), a ``paper`` case folder, a ``compare``
folder (comparison.csv) or a ``sweep`` folder (results.csv), without re-simulating.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def regenerate(folder: Path) -> list[Path]:
    from vc_traci.outputs import find_table, read_table

    from . import capacity_plots, convoy_plots, run_plots, sweep_plots

    written: list[Path] = []
    if (folder / "comparison.csv").is_file():
        written += capacity_plots.plot_comparison(folder)
    if (folder / "results.csv").is_file():
        written += sweep_plots.plot_sweep(folder)
    for case in [folder] + [d for d in sorted(folder.iterdir()) if d.is_dir()]:
        traj = find_table(case, "trajectory")
        if traj is None:
            continue
        if traj[2] or find_table(case, "stations", partial=False) is not None:
            written += run_plots.plot_run(case)  # a run folder, finished or partial
        else:  # a paper case
            traj = read_table(case, "trajectory")
            written += convoy_plots.plot_convoy(traj, case, f"({case.name})")
    return written


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m analysis", description=__doc__)
    parser.add_argument("folder", help="an output folder of run, paper, compare or sweep")
    args = parser.parse_args(argv)
    folder = Path(args.folder)
    if not folder.is_dir():
        print(f"error: {folder}: no such folder", file=sys.stderr)
        return 2
    import pandas as pd

    try:
        written = regenerate(folder)
    except FileNotFoundError as err:  # e.g. a compare folder without stations_by_mode.csv
        print(f"error: {err.filename}: missing: the folder is incomplete", file=sys.stderr)
        return 2
    except pd.errors.EmptyDataError as err:
        print(f"error: {folder}: an empty table ({err})", file=sys.stderr)
        return 2
    if not written and (folder / "results.csv").is_file():
        # A sweep that varies nothing (one run, or one value per parameter) has no figures.
        print(
            f"{folder / 'results.csv'}: nothing to draw: no swept parameter takes two values",
            file=sys.stderr,
        )
        return 0
    if not written:
        print(
            f"error: {folder}: no vc_traci outputs found (trajectory.parquet or .csv, "
            "comparison.csv, results.csv)",
            file=sys.stderr,
        )
        return 2
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
