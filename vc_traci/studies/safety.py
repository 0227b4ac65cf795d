"""The ``safety-table`` command: the true RBD margin of each formulation at several steps.

Rows: the paper's two cases (standalone) and a SUMO scenario (metro_line_one_way), at dt = 0.02,
0.1 and 0.2 s, for the paper's formulation (alpha = b^2), the paper's with alpha = b|b|, and the
discrete-time formulation (:mod:`vc_traci.control.discrete_barriers`). Margin = true gap - safe
gap (5) over every follower and step; collisions = a true gap below 0 (standalone) or SUMO's own
collision output. Fault scenarios (several delays, random delays, loss, a delay longer than
tau_max) run with the discrete formulation and are reported in ``faults.csv``.
"""

from __future__ import annotations

import json
import sys
from dataclasses import replace
from pathlib import Path

import pandas as pd

from .. import atomic
from ..control.barriers import ClassK
from ..control.channel import CombinedDelays, DelayEpisode, DelayEpisodes, RandomDelays
from ..control.controller import ControllerParams
from ..control.train import TrainParams
from ..standalone import LeaderProfile, simulate_convoys
from .isolation import run_json_child
from .paper import PAPER_CASES

DTS = (0.02, 0.1, 0.2)
FORMULATIONS = {
    "paper": {"formulation": "paper", "class_k": "square"},
    "paper_signed_square": {"formulation": "paper", "class_k": "signed_square"},
    "discrete": {"formulation": "discrete", "class_k": "square"},
}
COLUMNS = ["scenario", "dt", "formulation", "min_rbd_margin_m", "collisions", "infeasible_steps"]


def controller_for(base: ControllerParams, formulation: str) -> ControllerParams:
    f = FORMULATIONS[formulation]
    return replace(base, formulation=f["formulation"], class_k=ClassK(f["class_k"]))


def paper_row(case: str, dt: float, formulation: str) -> dict:
    r = simulate_convoys(
        [TrainParams()] * 3,
        controller_for(ControllerParams(), formulation),
        dt_s=dt,
        duration_s=200.0,
        delays=DelayEpisodes(PAPER_CASES[case]),
        record=False,
    )
    followers = r.is_follower
    return {
        "scenario": f"paper_{case}",
        "dt": dt,
        "formulation": formulation,
        "min_rbd_margin_m": float(r.min_margin_m[followers].min()),
        "collisions": int(r.collisions.sum()),
        "infeasible_steps": int(r.infeasible_steps.sum()),
    }


def sumo_row(scenario_path: str, dt: float, formulation: str) -> dict:
    """One SUMO run in a child interpreter (libsumo: one simulation per process)."""
    s = run_json_child(
        "vc_traci.studies.safety",
        [scenario_path, repr(dt), formulation],
        f"{scenario_path} at dt {dt} ({formulation})",
    )
    return {
        "scenario": Path(scenario_path).name,
        "dt": dt,
        "formulation": formulation,
        "min_rbd_margin_m": s["min_rbd_margin_m"],
        "collisions": s["collisions"],
        "infeasible_steps": s["infeasible_steps"],
    }


def _sumo_child(scenario_path: str, dt: float, formulation: str) -> dict:
    import tempfile

    from ..config import load_scenario
    from ..sumo.runner import run_scenario

    s = load_scenario(scenario_path)
    s = replace(s, step_length_s=dt, controller=controller_for(s.controller, formulation))
    with tempfile.TemporaryDirectory() as out:
        return run_scenario(
            s, out, progress=False, extra_sumo_args=["--no-warnings", "true"]
        ).summary


FAULTS = {
    "several_delays": lambda n: DelayEpisodes(
        [
            DelayEpisode(j, t, tau, t + 40.0)
            for j in range(n)
            for t, tau in ((20.0, 0.2), (70.0, 0.4), (130.0, 0.3))
        ]
    ),
    "random_delays": lambda n: RandomDelays(0.4, 0.0, seed=1),
    "packet_loss_20pct": lambda n: RandomDelays(0.0, 0.2, seed=2),
    "long_delay_3s": lambda n: DelayEpisodes([DelayEpisode(j, 90.0, 3.0, 125.0) for j in range(n)]),
    "all_faults": lambda n: CombinedDelays(
        [
            RandomDelays(0.4, 0.1, seed=3),
            DelayEpisodes([DelayEpisode(j, 95.0, 2.0, 130.0) for j in range(n)]),
        ]
    ),
}


def fault_rows(dt: float = 0.1, formulation: str = "discrete") -> list[dict]:
    rows = []
    for name, make in FAULTS.items():
        r = simulate_convoys(
            [TrainParams()] * 3,
            controller_for(ControllerParams(), formulation),
            dt_s=dt,
            duration_s=200.0,
            leader=LeaderProfile(),
            delays=make(2),
            record=False,
        )
        followers = r.is_follower
        rows.append(
            {
                "fault": name,
                "dt": dt,
                "formulation": formulation,
                "min_rbd_margin_m": float(r.min_margin_m[followers].min()),
                "collisions": int(r.collisions.sum()),
                "infeasible_steps": int(r.infeasible_steps.sum()),
            }
        )
    return rows


# SUMO fault scenarios: variants of a scenario folder that broke the SUMO path before.
SUMO_FAULTS = ("delays_every_link", "long_dwell", "hard_braking_leader")
SUMO_FAULT_COLUMNS = [
    "fault",
    "dt",
    "min_rbd_margin_m",
    "recomputed_min_margin_m",
    "collisions",
    "infeasible_steps",
    "follower_eb_steps",
    "sumo_emergency_braking_warnings",
    "teleports",
]
DELAY_TAU_S, DELAY_EPISODE_S, DELAY_PERIOD_S = 3.0, 20.0, 90.0
LONG_DWELL_S = 400.0  # longer than SUMO's default time-to-teleport (300 s)
HARD_DECEL, HARD_EMERGENCY_DECEL = 2.5, 3.0  # m/s^2, beyond the followers' default EB 1.8


def write_fault_scenario(src: str | Path, dst: str | Path, fault: str) -> Path:
    """Copy scenario folder ``src`` to ``dst`` with one fault:

    - ``delays_every_link``: on every link a delay of 3 s, in episodes of 20 s every 90 s
      (staggered by 7 s per link) for the whole run;
    - ``long_dwell``: the first convoy's leader dwells 400 s at its third station (longer than
      SUMO's default time-to-teleport);
    - ``hard_braking_leader``: every convoy leader gets a vType braking at decel 2.5 /
      emergencyDecel 3.0 m/s^2, and vc.toml gives it EB = 3.0 (what SUMO may make it do).
    """
    import shutil
    import xml.etree.ElementTree as ET

    from ..config import load_scenario, read_sumocfg

    if fault not in SUMO_FAULTS:
        raise ValueError(f"unknown fault {fault!r}")
    dst = Path(dst)
    shutil.copytree(src, dst)
    s = load_scenario(dst)
    toml = s.config_file.read_text(encoding="utf-8")
    if fault == "delays_every_link":
        end = s.end_s or 7200.0
        for j, follower in enumerate(sorted(s.predecessor)):
            start = (7.0 * j) % DELAY_PERIOD_S
            while start < end:
                toml += (
                    f'\n[[t2t.delays]]\nfollower = "{follower}"\nstart_s = {start!r}\n'
                    f"tau_s = {DELAY_TAU_S!r}\nend_s = {start + DELAY_EPISODE_S!r}\n"
                )
                start += DELAY_PERIOD_S
    else:
        leaders = {c[0] for c in s.convoys}
        first = s.convoys[0][0]
        for path in read_sumocfg(s.sumocfg, str(s.config_file))["route-files"]:
            tree = ET.parse(path)
            root = tree.getroot()
            changed = False
            for v in root.iter("vehicle"):
                if fault == "long_dwell" and v.get("id") == first:
                    stops = v.findall("stop")
                    stops[min(2, len(stops) - 1)].set("duration", repr(LONG_DWELL_S))
                    stops[min(2, len(stops) - 1)].attrib.pop("until", None)
                    changed = True
                if fault == "hard_braking_leader" and v.get("id") in leaders:
                    v.set("type", v.get("type", "DEFAULT_RAILTYPE") + "_hard")
                    changed = True
            if fault == "hard_braking_leader":
                for vt in list(root.iter("vType")):
                    if any(s.vehicles[t].vtype == vt.get("id") for t in leaders):
                        hard = ET.Element("vType", dict(vt.attrib))
                        hard.set("id", vt.get("id") + "_hard")
                        hard.set("decel", repr(HARD_DECEL))
                        hard.set("emergencyDecel", repr(HARD_EMERGENCY_DECEL))
                        root.insert(list(root).index(vt) + 1, hard)
                        params = s.train_for(vt.get("id")).as_dict()
                        params["emergency_brake"] = max(
                            params["emergency_brake"], HARD_EMERGENCY_DECEL
                        )
                        params["max_brake"] = max(params["max_brake"], HARD_EMERGENCY_DECEL)
                        toml += f'\n[trains."{vt.get("id")}_hard"]\n' + "".join(
                            f"{k} = {val!r}\n" for k, val in params.items()
                        )
            if changed:
                tree.write(path, encoding="UTF-8", xml_declaration=True)
    (dst / s.config_file.name).write_text(toml, encoding="utf-8")
    return dst


def sumo_fault_row(scenario_path: str | Path, fault: str, dt: float) -> dict:
    """One fault run in a child interpreter; the margin is also recomputed from a trajectory
    sampled every step (:func:`analysis.metrics.rbd_margins`)."""
    return run_json_child(
        "vc_traci.studies.safety",
        ["--fault", str(scenario_path), fault, repr(dt)],
        f"{scenario_path} with {fault} at dt {dt}",
    )


def run_fault(scenario_path, fault: str, dt: float, end_s: float | None = None) -> dict:
    """Run ``scenario_path`` with ``fault`` (:func:`write_fault_scenario`) at step ``dt``
    (until ``end_s`` if given) in this process; return its row of the SUMO fault table."""
    import tempfile

    from analysis import metrics

    from ..config import load_scenario
    from ..outputs import read_table
    from ..sumo.runner import run_scenario

    with tempfile.TemporaryDirectory() as tmp:
        folder = write_fault_scenario(scenario_path, Path(tmp) / "scenario", fault)
        s = load_scenario(folder)
        s = replace(s, step_length_s=dt, trajectory_every_s=dt, end_s=end_s or s.end_s)
        out = Path(tmp) / "out"
        summary = run_scenario(s, out, progress=False, round_csv=False).summary
        traj = read_table(out, "trajectory", ["time", "train", "position", "speed"])
        vtype = {v: info.vtype for v, info in s.vehicles.items()}
        trains = {v: s.train_for(vtype[v]) for v in s.convoy_of}
        margins = metrics.rbd_margins(
            traj,
            s.predecessor,
            {v: t.service_brake for v, t in trains.items()},
            {v: t.emergency_brake for v, t in trains.items()},
            {v: t.length_m for v, t in trains.items()},
            s.controller.d0_m,
        )
        log = (out / "sumo" / "sumo.log").read_text(encoding="utf-8", errors="replace")
    return {
        "fault": fault,
        "dt": dt,
        "min_rbd_margin_m": summary["min_rbd_margin_m"],
        "recomputed_min_margin_m": float(margins["margin_m"].min()),
        "collisions": summary["collisions"],
        "infeasible_steps": summary["infeasible_steps"],
        "follower_eb_steps": summary["follower_eb_steps"],
        "sumo_emergency_braking_warnings": summary["sumo_emergency_braking_warnings"],
        "teleports": log.count("Teleporting vehicle"),
    }


def sumo_fault_table(scenario_path, dts=DTS, progress: bool = True) -> pd.DataFrame:
    """Every SUMO fault: the delays at every dt in ``dts``, the others at the scenario's own."""
    from ..config import load_scenario

    own = load_scenario(scenario_path).step_length_s
    jobs = [("delays_every_link", dt) for dt in dts]
    jobs += [(f, own) for f in SUMO_FAULTS if f != "delays_every_link"]
    rows = []
    for fault, dt in _progress_iter(jobs, progress, "SUMO faults"):
        rows.append(sumo_fault_row(scenario_path, fault, dt))
    return pd.DataFrame(rows, columns=SUMO_FAULT_COLUMNS)


def _progress_iter(items, progress: bool, desc: str):
    if not progress:
        return items
    from tqdm import tqdm

    return tqdm(items, desc=desc, unit="run")


def safety_table(
    out_dir: str | Path,
    scenario: str | Path | None = "sumo_scenarios/metro_line_one_way",
    dts=DTS,
    formulations=tuple(FORMULATIONS),
    progress: bool = True,
):
    """Write ``safety.csv``, ``faults.csv`` and (with a SUMO scenario) ``sumo_faults.csv``
    into ``out_dir``; return the three tables (the last None without a scenario)."""
    jobs = [("paper", case, dt, f) for case in PAPER_CASES for dt in dts for f in formulations]
    if scenario is not None:
        jobs += [("sumo", str(scenario), dt, f) for dt in dts for f in formulations]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(jobs), desc="safety", unit="run")
    rows = []
    for kind, what, dt, f in jobs:
        rows.append(paper_row(what, dt, f) if kind == "paper" else sumo_row(what, dt, f))
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    table = pd.DataFrame(rows, columns=COLUMNS)
    faults = pd.DataFrame(fault_rows())
    out_dir = Path(out_dir)
    atomic.write_csv(out_dir / "faults.csv", faults)
    atomic.write_csv(out_dir / "safety.csv", table)
    sumo_faults = None
    if scenario is not None:
        sumo_faults = sumo_fault_table(scenario, dts, progress)
        atomic.write_csv(out_dir / "sumo_faults.csv", sumo_faults)
    return table, faults, sumo_faults


if __name__ == "__main__":  # child entry point of sumo_row and sumo_fault_row
    if sys.argv[1] == "--fault":
        print(json.dumps(run_fault(sys.argv[2], sys.argv[3], float(sys.argv[4]))))
    else:
        print(json.dumps(_sumo_child(sys.argv[1], float(sys.argv[2]), sys.argv[3])))
