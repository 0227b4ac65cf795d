"""The listener in a user's own loop that removes and commands trains: no exception out of
the listener, removed trains leave it cleanly (their followers are released), and a command
on a follower that the listener did not send is detected, counted and overridden at the next
step. Real SUMO (libsumo), one child interpreter per run."""

from pathlib import Path

import pytest
from conftest import run_python_json

ROOT = Path(__file__).resolve().parents[1]
METRO = ROOT / "sumo_scenarios" / "metro_line"

CHILD = """
import importlib, json, sys
import xml.etree.ElementTree as ET
import vc_traci
from vc_traci.sumo.connection import ensure_sumo_home, sumo_binary
ensure_sumo_home()
folder, out, kind, module, until = sys.argv[1:6]
traci = importlib.import_module(module)  # libsumo, or traci (its socket: subscriptions)
scenario = vc_traci.load_scenario(folder)
traci.start([sumo_binary(), "-c", str(scenario.sumocfg), "--step-length", "0.1",
             "--time-to-teleport", "-1", "--no-step-log", "true", "--no-warnings", "true",
             "--collision.action", "warn", "--collision-output", out + "/collisions.xml"])
vc = vc_traci.VirtualCouplingListener(traci, scenario)
listener = traci.addStepListener(vc)
plans = {
    # a middle train running, a leader, the last train of a convoy
    "remove": [(200.0, "c00.1"), (400.0, "c00.0"), (800.0, "c02.2")],
    # a follower dwelling at S02 (commanded to creep), a follower running (slowed by 3 %),
    # a leader (SUMO's train)
    "command": [(400.0, "c01.1"), (401.0, "c01.1"), (560.0, "c01.2"), (1000.0, "c03.0")],
}
minimum, done = float("inf"), []
while traci.simulation.getMinExpectedNumber() > 0 and traci.simulation.getTime() < float(until):
    traci.simulationStep()
    t = traci.simulation.getTime()
    for when, v in plans[kind]:
        if abs(t - when) < 1e-6 and v in traci.vehicle.getIDList():
            if kind == "remove":
                traci.vehicle.remove(v)
            else:
                traci.vehicle.setSpeed(v, max(0.1, traci.vehicle.getSpeed(v) * 0.97))
            done.append(v)
    if vc.followers and len(vc.rbd_margins()):
        minimum = min(minimum, float(vc.rbd_margins().min()))
traci.removeStepListener(listener)
traci.close()
collisions = sum(1 for _ in ET.parse(out + "/collisions.xml").getroot().iter("collision"))
print(json.dumps({"done": done, "min_margin": minimum, "collisions": collisions,
                  "foreign": vc.foreign_commands, "removed": vc.fleet.removed_by_others,
                  "events": [list(e) for e in vc.coupling_events]}))
"""


@pytest.mark.parametrize("module", ["libsumo", "traci"])
def test_trains_removed_by_the_users_loop_leave_the_listener_cleanly(tmp_path, module):
    """Found when reading them fails (a getter raises, a subscription has no results); over
    TraCI's socket (some 5 ms a step) only the first removal is run."""
    until = 1500 if module == "libsumo" else 260
    r = run_python_json(CHILD, METRO, tmp_path, "remove", module, until, cwd=tmp_path)
    removed = ["c00.1", "c00.0", "c02.2"] if module == "libsumo" else ["c00.1"]
    assert r["done"] == removed and r["removed"] == len(removed)
    assert r["collisions"] == 0 and r["min_margin"] >= -0.01
    # c00.1's follower c00.2 lost its predecessor mid-line: released to SUMO.
    released = [e for e in r["events"] if e[1] == "decoupling"]
    assert any(e[2] == "c00.2" and e[3] == "c00.1" for e in released), r["events"]


def test_a_command_the_listener_did_not_send_is_counted_and_overridden(tmp_path):
    """A dwelling follower told twice to creep at 0.1 m/s (less than one step of its braking:
    the second time its own command stays exactly 0, unchanged) and a running one slowed by
    3 %, from the user's loop: each is detected at the next step and sent the listener's own
    command again, changed or not. A command under speed mode 0 holds until replaced, so had
    one not been overridden it would be counted again at every later step: exactly 3 means all
    three were overridden at once. A leader's command is SUMO's business, not counted."""
    r = run_python_json(CHILD, METRO, tmp_path, "command", "libsumo", 1500, cwd=tmp_path)
    assert r["done"] == ["c01.1", "c01.1", "c01.2", "c03.0"]
    assert r["foreign"] == 3 and r["removed"] == 0
    assert r["collisions"] == 0
