"""Digests of every output a run writes, on the shipped scenarios and generated circuits, by the
fast path and the reference path: a refactor that must not change results compares them.

    python tools/outputs_digest.py --out before.json            # on the old code
    python tools/outputs_digest.py --out after.json --compare before.json

Each run is a child interpreter (libsumo: one simulation per process) writing full-precision
CSV tables; a digest is the SHA-256 of each table and of summary.json without what depends on
the machine (wall times, provenance). ``--compare`` exits 1 and names every digest that
differs. The fast path is plain getters + the compiled step + commands only on change; the
reference path is subscriptions + the numpy step + every command every step.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

CHILD = """
import dataclasses, json, sys
from vc_traci.config import load_scenario
from vc_traci.sumo.runner import run_scenario
folder, out, vc, path = sys.argv[1:5]
s = load_scenario(folder)
fast = path == "fast"
r = run_scenario(s, out, vc=vc == "vc", progress=False, round_csv=False, output_format="csv",
                 listener_options={"io": "getters" if fast else "subscriptions",
                                   "compiled": fast, "resend_every_step": not fast})
print(json.dumps(r.summary))
"""
TABLES = (
    "trajectory.csv", "stations.csv", "headways.csv", "passes.csv", "couplings.csv",
    "turnbacks.csv",
)  # fmt: skip
MACHINE = ("wall_s", "realtime_factor", "provenance", "scenario")  # "scenario": its path
# (fused_*: which path ran a step, not what it computed.)
MACHINE_PERF = ("membership_wall_s", "loop_wall_s", "fused_steps", "fused_handed_back")


def scenarios(work: Path) -> dict[str, tuple[Path, str]]:
    """name -> (scenario folder, "vc" or "novc")."""
    from make_circuit import write_circuit

    shipped = ROOT / "sumo_scenarios"
    out = {
        "metro_line_one_way": (shipped / "metro_line_one_way", "vc"),
        "metro_line_one_way-novc": (shipped / "metro_line_one_way", "novc"),
        "metro_mixed": (shipped / "metro_mixed", "vc"),
        "y_line": (shipped / "y_line", "vc"),
        "circuit": (shipped / "circuit", "vc"),
    }
    for seed in (2, 11, 13):
        folder = write_circuit(work / f"circuit{seed}", n_trains=30, seed=seed)
        toml = folder / "vc.toml"
        text = toml.read_text()
        toml.write_text(text[: text.index("[convoys]")] + '[coupling]\nmode = "dynamic"\n')
        out[f"circuit{seed}-dynamic"] = (folder, "vc")
    return out


def digest(out: Path, summary: dict) -> dict[str, str]:
    d = {name: hashlib.sha256((out / name).read_bytes()).hexdigest() for name in TABLES}
    s = {k: v for k, v in summary.items() if k not in MACHINE}
    s["perf"] = {k: v for k, v in s.get("perf", {}).items() if k not in MACHINE_PERF}
    d["summary"] = hashlib.sha256(json.dumps(s, sort_keys=True).encode()).hexdigest()
    return d


def run_one(name: str, folder: Path, vc: str, path: str, work: Path) -> tuple[str, dict]:
    out = work / f"{name}-{path}"
    proc = subprocess.run(
        [sys.executable, "-c", CHILD, str(folder), str(out), vc, path],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    if proc.returncode != 0:
        raise SystemExit(f"{name} ({path}) failed: {proc.stderr.strip().splitlines()[-1:]}")
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    return f"{name}/{path}", digest(out, summary)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="write the digests (JSON) here")
    ap.add_argument("--compare", help="digests of an earlier run to compare with")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", nargs="*", help="only these scenario names")
    args = ap.parse_args(argv)
    work = Path(tempfile.mkdtemp(prefix="vc_digest_"))
    try:
        jobs = [
            (name, folder, vc, path)
            for name, (folder, vc) in scenarios(work).items()
            if not args.only or name in args.only
            for path in ("fast", "reference")
        ]
        with ThreadPoolExecutor(args.workers) as pool:
            results = dict(pool.map(lambda j: run_one(*j, work), jobs))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    Path(args.out).write_text(json.dumps(results, indent=1, sort_keys=True) + "\n")
    print(f"{len(results)} runs digested into {args.out}")
    if not args.compare:
        return 0
    before = json.loads(Path(args.compare).read_text())
    differ = [
        f"{run}: {name}"
        for run, files in results.items()
        for name, h in files.items()
        if before.get(run, {}).get(name) != h
    ]
    for line in differ:
        print(f"differs: {line}")
    print("identical" if not differ else f"{len(differ)} digests differ")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
