"""Capacity studies: a saturated demand built from a scenario, run in three operating modes.

Saturation: ``n_convoys`` convoys (their trains copied from the scenario's first convoy) all wait
at the origin from t = 0; SUMO inserts each as soon as the mode allows (non-eager insertion
keeps a convoy's followers queued behind their leader). The line then runs at its capacity, and
trains/h and headways are measured at every station.

Modes:
- ``fixed_block``: every train independent, SUMO's Rail model and fixed-block signals;
- ``moving_block``: the same with ``--railsignal-moving-block`` (SUMO's standard rail following);
- ``virtual_coupling``: convoys under the HOCBF controller; convoys are separated by the
  line's fixed-block signals (``vc_signalling="moving_block"``: by SUMO's moving block). Within a
  convoy only the HOCBF spacing applies (followers run under speed mode 0).

Fixed block is the default between convoys because SUMO's moving-block insertion may put a new
convoy's leader into the gap in front of a previous convoy's follower still standing at the
origin (a follower with stale T2T data keeps still under (12)), and its own followers, inserted
without checks, then overlap that train.
"""

from __future__ import annotations

import copy
import json
import shutil
import sys
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

from .. import atomic
from ..config import Scenario, load_scenario, read_sumocfg
from ..errors import ConfigError
from .isolation import run_json_child

MODES = ("fixed_block", "moving_block", "virtual_coupling")
STATION_POLICIES = ("convoy", "sequential")
MOVING_BLOCK_ARGS = ["--railsignal-moving-block", "true"]
SIGNALLING = ("fixed_block", "moving_block")


def sumo_signalling_args(mode: str, vc_signalling: str = "fixed_block") -> list[str]:
    """SUMO options for a mode; VC convoys run between the signals of ``vc_signalling``."""
    if vc_signalling not in SIGNALLING:
        raise ConfigError("vc_signalling", f"must be one of {SIGNALLING}, got {vc_signalling!r}")
    moving = mode == "moving_block" or (
        mode == "virtual_coupling" and vc_signalling == "moving_block"
    )
    return list(MOVING_BLOCK_ARGS) if moving else []


DELAY_EPISODE_S = 60.0
DELAY_PERIOD_S = 300.0


def _route_elements(scenario: Scenario):
    files = read_sumocfg(scenario.sumocfg, str(scenario.config_file))
    roots = [ET.parse(p).getroot() for p in files["route-files"]]
    vehicles = {v.get("id"): v for r in roots for v in r.iter("vehicle")}
    shared = [e for r in roots for e in r if e.tag in ("vType", "route", "vTypeDistribution")]
    return files, vehicles, shared


def write_saturated_scenario(
    scenario: Scenario,
    out_dir: Path,
    mode: str,
    n_convoys: int,
    convoy_size: int | None = None,
    duration_s: float = 3600.0,
    controller_overrides: dict | None = None,
    delays_tau_s: float | None = None,
    headway_s: float | None = None,
    platforms: str | None = None,
) -> Path:
    """Write a scenario folder with a saturated demand for ``mode``; return the folder.

    ``headway_s`` instead releases one convoy every ``headway_s`` (a timetable, not
    saturation). ``delays_tau_s`` gives every link recurring delay episodes (9) of tau: each
    ``DELAY_EPISODE_S`` long, one every ``DELAY_PERIOD_S``, staggered across links. (A delay
    for the whole run would keep a stopped follower cruising at 0 m/s under (12) for ever.)
    """
    if mode not in MODES:
        raise ConfigError("mode", f"must be one of {MODES}, got {mode!r}")
    if n_convoys < 1:
        raise ConfigError("n_convoys", f"must be >= 1, got {n_convoys}")
    files, vehicles, shared = _route_elements(scenario)
    template = [vehicles[v] for v in scenario.convoys[0]]
    size = convoy_size or len(template)
    if size < 1:
        raise ConfigError("convoy_size", f"must be >= 1, got {size}")
    lead_pos = float(template[0].get("departPos", "0"))
    d0_m = float((controller_overrides or {}).get("d0_m", scenario.controller.d0_m))
    # Front positions of a convoy standing d0 apart, each train with its own vType's length.
    lengths = [
        scenario.train_for(template[min(k, len(template) - 1)].get("type", "")).length_m
        for k in range(size)
    ]
    fronts = [lead_pos - sum(lengths[:k]) - k * d0_m for k in range(size)]
    if mode == "virtual_coupling" and fronts[-1] < 0:  # SUMO counts it from the lane's end
        raise ConfigError(
            "convoy_size",
            f"{size} trains {d0_m:g} m apart do not fit behind the leader's departPos "
            f"{lead_pos:g} m (the last would start at {fronts[-1]:g} m)",
        )

    out_dir.mkdir(parents=True, exist_ok=True)
    root = ET.Element("routes")
    for e in shared:
        root.append(copy.deepcopy(e))
    convoys = []
    for c in range(n_convoys):
        ids = []
        for k in range(size):
            v = copy.deepcopy(template[min(k, len(template) - 1)])
            vid = f"sat{c:03d}.{k}"
            v.set("id", vid)
            v.set("depart", repr(c * headway_s) if headway_s else "0")
            v.set("departSpeed", "0")
            if mode == "virtual_coupling":
                v.set("departPos", repr(fronts[k]))
                if k:
                    v.set("insertionChecks", "none")
            else:
                # Independent trains: each departs from the platform end once its block is free.
                v.set("departPos", repr(lead_pos))
                v.attrib.pop("insertionChecks", None)
            root.append(v)
            ids.append(vid)
        convoys.append(ids)
    ET.indent(root)
    atomic.write_text(out_dir / "saturated.rou.xml", ET.tostring(root, encoding="unicode"))
    for key in ("net-file", "additional-files"):
        for p in files[key]:
            shutil.copy2(p, out_dir / p.name)
    adds = ",".join(p.name for p in files["additional-files"])
    cfg = (
        f'<configuration><input><net-file value="{files["net-file"][0].name}"/>'
        f'<route-files value="saturated.rou.xml"/>'
        + (f'<additional-files value="{adds}"/>' if adds else "")
        + f'</input><time><begin value="0"/><end value="{duration_s}"/></time>'
        '<processing><collision.action value="warn"/>'
        '<collision.check-junctions value="true"/>'
        '<collision.mingap-factor value="0"/></processing>'
        '<report><no-step-log value="true"/></report></configuration>'
    )
    atomic.write_text(out_dir / "saturated.sumocfg", cfg)
    ctrl = {**_controller_table(scenario), **(controller_overrides or {})}
    lines = [
        'sumocfg = "saturated.sumocfg"',
        f"step_length_s = {scenario.step_length_s!r}",
        f"end_s = {float(duration_s)!r}",
        "trajectory_every_s = 2.0",
        f'station_policy = "{scenario.station_policy}"',
        "[controller]",
    ]
    lines += [f"{k} = {_toml(v)}" for k, v in ctrl.items()]
    lines += ["[train]"] + [f"{k} = {v!r}" for k, v in scenario.train.as_dict().items()]
    for vtype, params in scenario.trains.items():
        lines += [f'[trains."{vtype}"]'] + [f"{k} = {v!r}" for k, v in params.as_dict().items()]
    lines += [
        "[convoys]",
        "explicit = ["
        + ", ".join("[" + ", ".join(f'"{t}"' for t in c) + "]" for c in convoys)
        + "]",
    ]
    if delays_tau_s:
        links = [f for c in convoys for f in c[1:]]
        for j, f in enumerate(links):
            start = (j * 37.0) % DELAY_PERIOD_S
            while start < duration_s:
                lines += [
                    "[[t2t.delays]]",
                    f'follower = "{f}"',
                    f"start_s = {start!r}",
                    f"tau_s = {float(delays_tau_s)!r}",
                    f"end_s = {start + DELAY_EPISODE_S!r}",
                ]
                start += DELAY_PERIOD_S
    atomic.write_text(out_dir / "vc.toml", "\n".join(lines) + "\n")
    return out_dir


def _controller_table(s: Scenario) -> dict:
    return s.controller.as_mapping()


def _toml(v) -> str:
    return f'"{v}"' if isinstance(v, str) else repr(v)


def run_mode(folder: str, out: str, mode: str, vc_signalling: str = "fixed_block") -> dict:
    """Run one saturated scenario (in a child process: one libsumo simulation per process)."""
    from ..sumo.runner import run_scenario

    scenario = load_scenario(folder)
    extra = sumo_signalling_args(mode, vc_signalling)
    result = run_scenario(
        scenario,
        out,
        vc=mode == "virtual_coupling",
        progress=False,
        extra_sumo_args=extra + ["--no-warnings", "true"],
    )
    return result.summary


def run_in_child(folder: str, out: str, mode: str, vc_signalling: str = "fixed_block") -> dict:
    """``run_mode`` in a fresh interpreter (:mod:`vc_traci.studies.isolation`)."""
    return run_json_child(
        "vc_traci.studies.capacity", [folder, out, mode, vc_signalling], f"{mode} run"
    )


def compare(
    scenario_path: str | Path,
    out_dir: str | Path,
    n_convoys: int = 40,
    duration_s: float = 3600.0,
    policies=("convoy",),
    modes=MODES,
    progress: bool = True,
    vc_signalling: str = "fixed_block",
) -> pandas.DataFrame:  # noqa: F821
    """Saturate the line in each mode; write comparison.csv and figures; return the table."""
    import pandas as pd

    from analysis import capacity_plots

    scenario = load_scenario(scenario_path)
    out_dir = Path(out_dir)
    jobs = []
    for mode in modes:
        for policy in policies if mode == "virtual_coupling" else ("independent",):
            label = mode if policy in ("convoy", "independent") else f"{mode}_{policy}"
            jobs.append((mode, policy, label))
    rows = []
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(jobs), desc="modes", unit="run")
    for mode, policy, label in jobs:
        s = scenario
        if policy == "sequential":
            s = replace(scenario, station_policy=policy)
        folder = write_saturated_scenario(
            s, out_dir / label / "scenario", mode, n_convoys, duration_s=duration_s
        )
        summary = run_in_child(str(folder), str(out_dir / label), mode, vc_signalling)
        for st in summary["stations"]:
            rows.append(
                {
                    "mode": label,
                    "station": st["station"],
                    "trains_per_h": st["trains_per_h"],
                    "convoys_per_h": st["convoys_per_h"],
                    "min_headway_s": st["min_headway_s"],
                    "mean_headway_s": st["mean_headway_s"],
                    "trains": st["trains"],
                }
            )
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    table = pd.DataFrame(rows)
    atomic.write_csv(out_dir / "comparison.csv", table)
    capacity_plots.plot_comparison(out_dir)
    return table


def ratio_table(table) -> str:
    """Mean trains/h per mode over stations, and ratios to fixed block and moving block."""
    means = table.groupby("mode", sort=False)[
        ["trains_per_h", "min_headway_s", "mean_headway_s"]
    ].mean()
    fb = means["trains_per_h"].get("fixed_block")
    mb = means["trains_per_h"].get("moving_block")
    lines = [
        f"{'mode':28} {'trains/h':>9} {'min hw s':>9} {'mean hw s':>10} {'/fixed':>7} "
        f"{'/moving':>8}"
    ]
    for mode, r in means.iterrows():

        def ratio(base, value=r["trains_per_h"]):
            return f"{value / base:7.2f}" if base else f"{'-':>7}"

        lines.append(
            f"{mode:28} {r['trains_per_h']:9.1f} {r['min_headway_s']:9.1f} "
            f"{r['mean_headway_s']:10.1f} {ratio(fb)} {ratio(mb):>8}"
        )
    lines.append(
        "means over stations; trains/h = 3600 (n - 1) / (t_last - t_first) of platform "
        "passes in the saturated hour"
    )
    return "\n".join(lines)


if __name__ == "__main__":  # child entry point of run_in_child
    print(json.dumps(run_mode(*sys.argv[1:5])))
