import ctypes
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
METRO = ROOT / "sumo_scenarios" / "metro_line_one_way"

STRAIGHT_NODES = """<nodes>
  <node id="A" x="0" y="0"/>
  <node id="B" x="6000" y="0"/>
</nodes>"""
STRAIGHT_EDGES = """<edges>
  <edge id="track" from="A" to="B" numLanes="1" speed="30" allow="subway"/>
</edges>"""
STRAIGHT_ROUTES = """<routes>
  <vType id="metro" vClass="subway" length="100" minGap="10" maxSpeed="30" decel="1.5"
         emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom" mass="383000"
         massFactor="1" maxTraction="766.0" maxPower="30000" resCoef_constant="4.50408"
         resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/>
  <route id="r" edges="track"/>
  <vehicle id="t.0" type="metro" route="r" depart="0" departPos="420" departSpeed="0"/>
  <vehicle id="t.1" type="metro" route="r" depart="0" departPos="310" departSpeed="0"
           insertionChecks="none"/>
  <vehicle id="t.2" type="metro" route="r" depart="0" departPos="200" departSpeed="0"
           insertionChecks="none"/>
</routes>"""
STRAIGHT_CFG = """<configuration>
  <input><net-file value="straight.net.xml"/><route-files value="straight.rou.xml"/></input>
  <time><begin value="0"/><end value="400"/></time>
  <processing><collision.mingap-factor value="0"/></processing>
  <report><no-step-log value="true"/></report>
</configuration>"""
STRAIGHT_VC = """sumocfg = "straight.sumocfg"
step_length_s = 0.02
[controller]
d0_m = 10.0
eps_c_s = 5.0
[convoys]
explicit = [["t.0", "t.1", "t.2"]]
"""


def run_python_json(code: str, *args, cwd=None, timeout: float = 300) -> dict:
    """Run ``code`` in a fresh interpreter (libsumo: one simulation per process) with ``args``;
    assert it succeeded and return the JSON of its last line of output."""
    proc = subprocess.run(
        [sys.executable, "-c", code, *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=timeout,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


PR_SET_CHILD_SUBREAPER = 36  # linux/prctl.h


def _adopt_orphans(on: bool) -> None:
    """This process as the subreaper of its descendants: an orphan becomes its child."""
    libc = ctypes.CDLL(None, use_errno=True)
    assert libc.prctl(PR_SET_CHILD_SUBREAPER, int(on), 0, 0, 0) == 0, ctypes.get_errno()


def orphan_exit_code(child, kill_parent, hang_guard_s: float = 120.0) -> int:
    """Freeze the run child ``child`` (a psutil.Process; SIGSTOP: it cannot finish its run now,
    however fast or slow the machine), call ``kill_parent()`` (its parent must die), let the
    child go on once it is orphaned, and return its exit code (negative: killed by a signal).
    This process adopts the orphan (a subreaper) to read that code. A run child that ends
    itself because its parent died exits with ``isolation.EXIT_PARENT_GONE``; one that ignored
    its parent's death would run to its end (0). ``hang_guard_s`` bounds every wait only so
    that a child that never ends fails the test instead of hanging the suite."""
    old_parent = child.ppid()
    child.send_signal(signal.SIGSTOP)
    _adopt_orphans(True)
    try:
        kill_parent()
        deadline = time.monotonic() + hang_guard_s
        while child.ppid() == old_parent and time.monotonic() < deadline:
            time.sleep(0.01)
        child.send_signal(signal.SIGCONT)
        while time.monotonic() < deadline:
            done, status = os.waitpid(child.pid, os.WNOHANG)
            if done:
                return os.waitstatus_to_exitcode(status)
            time.sleep(0.05)
        child.kill()
        raise AssertionError(f"the orphaned run child {child.pid} did not end")
    finally:
        _adopt_orphans(False)


def build_net(folder: Path, name: str, nodes_xml: str, edges_xml: str, *options: str) -> Path:
    """Write ``name``.nod/.edg.xml in ``folder`` and build ``name``.net.xml with the wheel's
    netconvert (SUMO_HOME from the wheel); returns the net file."""
    import sumolib

    from vc_traci.sumo.connection import ensure_sumo_home

    ensure_sumo_home()
    (folder / f"{name}.nod.xml").write_text(nodes_xml)
    (folder / f"{name}.edg.xml").write_text(edges_xml)
    subprocess.run(
        [
            sumolib.checkBinary("netconvert"),
            "-n",
            f"{name}.nod.xml",
            "-e",
            f"{name}.edg.xml",
            "-o",
            f"{name}.net.xml",
            *options,
        ],
        cwd=folder,
        check=True,
        capture_output=True,
    )
    return folder / f"{name}.net.xml"


def write_flow_ring(folder: Path) -> None:
    """A SUMO rail scenario as a third party writes one: a ring of 8 rail-signal nodes (~6.1
    km), stations S1..S4 on every other edge, a flow of 4 trains 180 s apart on a route
    repeated 6 times (cycleTime 720 s) with ``until`` stops (SUMO shifts them per vehicle)."""
    import math
    import re

    n, radius = 8, 1000.0
    nodes = "\n".join(
        f'  <node id="n{k}" x="{radius * math.cos(2 * math.pi * k / n):.2f}" '
        f'y="{radius * math.sin(2 * math.pi * k / n):.2f}" type="rail_signal"/>'
        for k in range(n)
    )
    edges = "\n".join(
        f'  <edge id="e{k}" from="n{k}" to="n{(k + 1) % n}" numLanes="1" speed="22" '
        'allow="subway"/>'
        for k in range(n)
    )
    build_net(folder, "ring", f"<nodes>\n{nodes}\n</nodes>", f"<edges>\n{edges}\n</edges>")
    stops = "\n".join(
        f'  <trainStop id="S{j + 1}" lane="e{2 * j}_0" startPos="200" endPos="500"/>'
        for j in range(4)
    )
    (folder / "stops.add.xml").write_text(f"<additional>\n{stops}\n</additional>")
    vtype = re.search(r"<vType .*?/>", STRAIGHT_ROUTES, re.S).group(0)
    ring = " ".join(f"e{k}" for k in range(n))
    (folder / "ring.rou.xml").write_text(
        f"""<routes>
  {vtype}
  <route id="loop" edges="{ring}" repeat="6" cycleTime="720">
    <stop busStop="S1" duration="20" until="60"/>
    <stop busStop="S2" duration="20" until="240"/>
    <stop busStop="S3" duration="20" until="420"/>
    <stop busStop="S4" duration="20" until="600"/>
  </route>
  <flow id="f_0" type="metro" route="loop" begin="0" period="180" number="4" departPos="100"
        departSpeed="0"/>
</routes>"""
    )
    (folder / "ring.sumocfg").write_text(
        """<configuration>
  <input><net-file value="ring.net.xml"/><route-files value="ring.rou.xml"/>
    <additional-files value="stops.add.xml"/></input>
  <time><begin value="0"/><end value="4000"/></time>
  <processing><collision.mingap-factor value="0"/></processing>
  <report><no-step-log value="true"/></report>
</configuration>"""
    )


@pytest.fixture(scope="session")
def straight_scenario(tmp_path_factory) -> Path:
    """A 6 km straight track with a 3-train convoy, its net built by the wheel's netconvert."""
    d = tmp_path_factory.mktemp("straight")
    build_net(d, "straight", STRAIGHT_NODES, STRAIGHT_EDGES)
    (d / "straight.rou.xml").write_text(STRAIGHT_ROUTES)
    (d / "straight.sumocfg").write_text(STRAIGHT_CFG)
    (d / "vc.toml").write_text(STRAIGHT_VC)
    return d


@pytest.fixture
def metro_copy(tmp_path) -> Path:
    """A private copy of the metro_line_one_way scenario to break in tests."""
    dst = tmp_path / "metro_line_one_way"
    shutil.copytree(METRO, dst)
    return dst
