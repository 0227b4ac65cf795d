"""Write a scenario where two branches merge at a junction that no signal of its own protects.

``python tools/make_merge.py DIR [--signals] [--x-depart S] [--a-convoy] [--delay S]`` writes
a network, routes and a ``vc.toml``: a static convoy of three trains (B0 leading, B1 and B2
following) on the minor branch B and a SUMO-driven train X on the major branch A (with
``--a-convoy``, a second convoy A0, A1, A2 instead), departing ``--x-depart`` s after the B
convoy (B departs later where it is negative), so that both reach the merge node M at about
the same time; ``--delay`` delays every T2T link from 60 s to 240 s. M is a ``priority`` node
(A's edges have the higher priority); with ``--signals`` a rail signal stands on each branch
1 km before M, whose block runs through M to the trunk's first signal (so M is protected only
from far upstream, by signals that are no merge signals of their own). Used by
``tests/test_sumo_junctions.py``.

    A: a0 ----------- as ----------- M --- t1 ------------- t2
    B: b0 ----------- bs -------/
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

LINE_SPEED = 22.22
HEAD = '<?xml version="1.0" encoding="UTF-8"?>\n'
VTYPE = (
    '<vType id="metro" vClass="subway" length="100" minGap="10" maxSpeed="22.22" accel="2.0" '
    'decel="1.5" emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom" '
    'mass="383000" massFactor="1" maxTraction="766.0" maxPower="17100" '
    'resCoef_constant="4.50408" resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/>'
)


def write_merge(
    out_dir,
    signals: bool = False,
    x_depart_s: float = 20.0,
    a_convoy: bool = False,
    delay_s: float = 0.0,
) -> Path:
    """``a_convoy``: a convoy A0, A1, A2 on branch A instead of the single train X (racing from
    both branches); ``delay_s``: every T2T link delayed this much from 60 s to 240 s."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    upstream = "rail_signal" if signals else "priority"
    nodes = [
        ("a0", 0, 0, "dead_end"),
        ("as", 2000, 0, upstream),
        ("M", 3000, 0, "priority"),
        ("b0", 0, -200, "dead_end"),
        ("bs", 2000, -200, upstream),
        ("t1", 4000, 0, "rail_signal"),
        ("t2", 7000, 0, "dead_end"),
    ]
    edges = [
        ("a_0", "a0", "as", 2),
        ("a_1", "as", "M", 2),
        ("b_0", "b0", "bs", 1),
        ("b_1", "bs", "M", 1),
        ("t_0", "M", "t1", 2),
        ("t_1", "t1", "t2", 2),
    ]
    (out / "merge.nod.xml").write_text(
        HEAD
        + "<nodes>\n"
        + "".join(f'    <node id="{n}" x="{x}" y="{y}" type="{k}"/>\n' for n, x, y, k in nodes)
        + "</nodes>\n"
    )
    (out / "merge.edg.xml").write_text(
        HEAD
        + "<edges>\n"
        + "".join(
            f'    <edge id="{e}" from="{a}" to="{b}" priority="{p}" numLanes="1" '
            f'speed="{LINE_SPEED}" allow="subway" spreadType="center"/>\n'
            for e, a, b, p in edges
        )
        + "</edges>\n"
    )
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from vc_traci.sumo.platforms import BUILD_OPTIONS, netconvert

    netconvert(
        [
            "--node-files", "merge.nod.xml", "--edge-files", "merge.edg.xml",
            "--output-file", "merge.net.xml", *BUILD_OPTIONS,
        ],
        out,
    )  # fmt: skip
    # A negative offset: branch B departs that much later instead.
    t_a, t_b = max(x_depart_s, 0.0), max(-x_depart_s, 0.0)
    trains = [(f"B{k}", "B", t_b, 550.0 - 110.0 * k) for k in range(3)]
    if a_convoy:
        trains += [(f"A{k}", "A", t_a, 550.0 - 110.0 * k) for k in range(3)]
    else:
        trains.append(("X", "A", t_a, 550.0))
    convoys = '[["B0", "B1", "B2"]' + (', ["A0", "A1", "A2"]]' if a_convoy else "]")
    followers = ["B1", "B2"] + (["A1", "A2"] if a_convoy else [])
    delays = "".join(
        f'\n[[t2t.delays]]\nfollower = "{f}"\nstart_s = 60.0\ntau_s = {delay_s}\nend_s = 240.0\n'
        for f in followers
        if delay_s > 0
    )
    vehicles = "".join(
        f'    <vehicle id="{v}" type="metro" route="{r}" depart="{t:g}" departPos="{p:g}" '
        f'departSpeed="0" arrivalPos="max" insertionChecks="none"/>\n'
        for v, r, t, p in sorted(trains, key=lambda x: x[2])
    )
    (out / "merge.rou.xml").write_text(
        HEAD
        + "<routes>\n    "
        + VTYPE
        + "\n"
        + '    <route id="A" edges="a_0 a_1 t_0 t_1"/>\n'
        + '    <route id="B" edges="b_0 b_1 t_0 t_1"/>\n'
        + vehicles
        + "</routes>\n"
    )
    (out / "merge.sumocfg").write_text(
        HEAD
        + "<configuration>\n"
        + '    <input><net-file value="merge.net.xml"/><route-files value="merge.rou.xml"/>'
        + "</input>\n"
        + '    <time><begin value="0"/><end value="1200"/><step-length value="0.1"/></time>\n'
        + '    <processing><collision.action value="warn"/>'
        + '<collision.check-junctions value="true"/>'
        + '<collision.mingap-factor value="0"/></processing>\n'
        + '    <report><no-step-log value="true"/></report>\n'
        + "</configuration>\n"
    )
    (out / "vc.toml").write_text(
        'sumocfg = "merge.sumocfg"\nstep_length_s = 0.1\n\n'
        '[controller]\nd0_m = 10.0\neps_c_s = 5.0\nformulation = "discrete"\n\n'
        "[train]\nmass_kg = 383000.0\nlength_m = 100.0\n\n"
        f"[convoys]\nexplicit = {convoys}\n" + delays
    )
    return out


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dir")
    p.add_argument("--signals", action="store_true")
    p.add_argument("--x-depart", type=float, default=20.0)
    p.add_argument("--a-convoy", action="store_true")
    p.add_argument("--delay", type=float, default=0.0)
    a = p.parse_args(argv)
    print(write_merge(a.dir, a.signals, a.x_depart, a.a_convoy, a.delay))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
