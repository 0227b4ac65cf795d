"""Record and replay of a run's commands (vc_traci.sumo.replay, the floor of bench-scale), with
real libsumo: the replay is the same run, and a replay that differs by one command is seen."""

import textwrap
from pathlib import Path

from conftest import run_python_json

SCENARIO = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "metro_line_one_way"

CHILD = textwrap.dedent(
    """
    import dataclasses, json, pickle, sys
    from pathlib import Path
    from vc_traci.config import load_scenario
    from vc_traci.sumo import connection, replay, runner
    mode, folder, out, commands = sys.argv[1:5]
    s = dataclasses.replace(load_scenario(folder), end_s=300.0)
    if mode == "record":
        api = connection.api_module()
        log = replay.CommandLog(s.step_length_s)
        with replay.recording(api, log):
            runner.run_scenario(s, out, vc=True, progress=False)
        Path(commands).write_bytes(pickle.dumps(log))
        print(json.dumps({"odometer_sum_m": log.odometer_sum_m, "commands": len(log)}))
    else:
        log = pickle.loads(Path(commands).read_bytes())
        if mode == "drop_one":  # the first speed command of the run's middle step
            k = sorted(k for k, calls in log.by_step.items()
                       if any(name == "setSpeed" for name, _ in calls))[len(log.by_step) // 2]
            calls = log.by_step[k]
            calls.pop(next(i for i, (name, _) in enumerate(calls) if name == "setSpeed"))
        Path(out, "sumo").mkdir(parents=True, exist_ok=True)
        api = connection.start(runner.sumo_args(s, Path(out, "sumo")))
        r = replay.replay(api, log, s.end_s)
        api.close()
        print(json.dumps(r))
    """
)


def _child(mode, tmp_path):
    return run_python_json(CHILD, mode, SCENARIO, tmp_path / mode, tmp_path / "c.pkl")


def test_a_replay_of_the_commands_is_the_same_run_and_one_command_less_is_not(tmp_path):
    recorded = _child("record", tmp_path)
    assert recorded["commands"] > 1000  # speed modes, stops removed, speeds
    same = _child("replay", tmp_path)
    assert same["sim_s"] == 300.0
    assert same["odometer_sum_m"] == recorded["odometer_sum_m"]
    differs = _child("drop_one", tmp_path)
    assert differs["odometer_sum_m"] != recorded["odometer_sum_m"]
