"""The listener in a user's own loop that removes and commands trains: no exception out of
the listener, removed trains leave it cleanly (their followers are released), and a command
on a follower that the listener did not send is detected, counted and overridden at the next
step. Real SUMO (libsumo), one child interpreter per run."""

from pathlib import Path

import pytest
from conftest import run_python_json

ROOT = Path(__file__).resolve().parents[1]
METRO = ROOT / "sumo_scenarios" / "metro_line_one_way"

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
    "remove": [(200.0, "remove", "c00.1", 0), (400.0, "remove", "c00.0", 0),
               (800.0, "remove", "c02.2", 0)],
    # a follower dwelling at S02 (commanded to creep), a follower running (slowed by 3 %),
    # a leader (SUMO's train)
    "command": [(400.0, "speed", "c01.1", 0), (401.0, "speed", "c01.1", 0),
                (560.0, "speed", "c01.2", 0), (1000.0, "speed", "c03.0", 0)],
    # slowDown, setStop, moveTo on leaders and followers; signals forced red for 60 s
    "others": [(300.0, "slow", "c00.0", 0), (320.0, "slow", "c00.1", 0),
               (350.0, "stop", "c01.1", 0), (360.0, "stop", "c01.0", 0),
               (700.0, "move", "c02.1", 5.0), (720.0, "move", "c02.2", -20.0),
               (740.0, "move", "c02.0", -5.0), (760.0, "move", "c02.0", 20.0),
               (1000.0, "red", "c03.1", 0), (1300.0, "red", "c04.0", 0)],
    # simulationStep(t): 50 s in one call
    "jump": [(100.0, "jump", "c00.0", 50.0)],
}
v_api, forced = traci.vehicle, []


def act(t, what, v, amount):
    speed = v_api.getSpeed(v)
    if what == "remove":
        v_api.remove(v)
    elif what == "speed":
        v_api.setSpeed(v, max(0.1, speed * 0.97))
    elif what == "slow":
        v_api.slowDown(v, max(speed - 2.0, 0.0), 5.0)
    elif what == "stop":  # halfway along the third edge ahead, 20 s
        route = v_api.getRoute(v)
        edge = route[min(v_api.getRouteIndex(v) + 3, len(route) - 1)]
        v_api.setStop(v, edge, pos=0.5 * traci.lane.getLength(edge + "_0"), duration=20.0)
    elif what == "move":  # along its lane by ``amount`` [m]
        lane = v_api.getLaneID(v)
        pos = v_api.getLanePosition(v) + amount
        v_api.moveTo(v, lane, min(max(pos, 0.0), traci.lane.getLength(lane)))
    elif what == "jump":  # SUMO on by ``amount`` [s] in one call
        traci.simulationStep(t + amount)
    elif what == "red":  # the next signal ahead of v, red for 60 s
        tls = v_api.getNextTLS(v)[0][0]
        n = len(traci.trafficlight.getRedYellowGreenState(tls))
        traci.trafficlight.setRedYellowGreenState(tls, "r" * n)
        forced.append((t + 60.0, tls))


minimum, done, arrived = float("inf"), [], []
while traci.simulation.getMinExpectedNumber() > 0 and traci.simulation.getTime() < float(until):
    traci.simulationStep()
    t = traci.simulation.getTime()
    arrived += traci.simulation.getArrivedIDList()
    for when, what, v, amount in plans[kind]:
        if abs(t - when) < 1e-6 and v in v_api.getIDList():
            act(t, what, v, amount)
            done.append(v)
    for when, tls in forced:
        if abs(t - when) < 1e-6:
            traci.trafficlight.setProgram(tls, "0")  # back to the rail signal's own logic
    if vc.followers and len(vc.rbd_margins()):
        minimum = min(minimum, float(vc.rbd_margins().min()))
traci.removeStepListener(listener)
traci.close()
collisions = sum(1 for _ in ET.parse(out + "/collisions.xml").getroot().iter("collision"))
print(json.dumps({"done": done, "min_margin": minimum, "collisions": collisions,
                  "foreign": vc.foreign_commands, "removed": vc.fleet.removed_by_others,
                  "undone": vc.moves.undone, "kept": vc.moves.kept, "skipped": vc.skipped_steps,
                  "arrived": arrived,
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


def test_the_users_slowdown_setstop_moveto_and_red_signals_keep_every_convoy_safe(tmp_path):
    """slowDown on a leader and a follower; setStop on a follower (SUMO's stops override
    setSpeed: the listener removes it before SUMO's next step, counted) and on a leader (its
    convoy stops with it); moveTo a follower 5 m toward its predecessor and a leader 5 m back
    toward its follower (undone: put back where their own motion took them), a leader 20 m on
    and the last follower 20 m back (kept: the gaps grew); the next signal ahead of a follower
    and of a leader forced red for 60 s. No exception, no collision, the RBD kept, every train
    of the five convoys arrives."""
    r = run_python_json(CHILD, METRO, tmp_path, "others", "libsumo", 2500, cwd=tmp_path)
    assert len(r["done"]) == 10, r["done"]
    assert r["collisions"] == 0 and r["min_margin"] >= -0.01, r
    assert r["undone"] == 2 and r["kept"] == 2, r
    # slowDown on c00.1 (one step off its command) and the stop given to c01.1.
    assert r["foreign"] == 2 and r["removed"] == 0 and r["skipped"] == 0, r
    assert {f"c0{k}.{j}" for k in range(5) for j in range(3)} <= set(r["arrived"]), r["arrived"]
    assert not any(e[1] == "decoupling" for e in r["events"]), r["events"]


def test_a_multi_step_call_is_counted_and_reported(tmp_path):
    """simulationStep(t) runs SUMO to t with the listener called once: the steps it missed
    (the followers were not controlled in them) are counted."""
    r = run_python_json(CHILD, METRO, tmp_path, "jump", "libsumo", 200, cwd=tmp_path)
    assert r["done"] == ["c00.0"] and r["skipped"] == 499, r
