"""The SUMO plugin and the standalone simulator run the same controller: same trajectories."""

import numpy as np

from vc_traci.config import load_scenario
from vc_traci.controller import ControllerParams
from vc_traci.standalone import LeaderProfile, simulate_convoys
from vc_traci.sumo import connection
from vc_traci.sumo.plugin import VirtualCouplingListener
from vc_traci.train import TrainParams

DT = 0.02
DURATION = 200.0


def test_follower_positions_match_standalone_step_by_step(straight_scenario):
    scenario = load_scenario(straight_scenario)
    profile = LeaderProfile()
    api = connection.start(
        ["-c", str(scenario.sumocfg), "--step-length", str(DT), "--no-warnings", "true"]
    )
    try:
        # The plugin as a user would attach it: a step listener on their own loop.
        vc = VirtualCouplingListener(api, scenario)
        listener_id = api.addStepListener(vc)
        positions, speeds, commanded = [], [], []
        t0 = None
        while True:
            api.simulationStep()
            if t0 is None:
                t0 = vc.time_s
                api.vehicle.setSpeedMode("t.0", 0)
            k = int(round((vc.time_s - t0) / DT))
            if k > int(round(DURATION / DT)):
                break
            ids = ["t.0", "t.1", "t.2"]
            rows = [vc.row_of[i] for i in ids]
            positions.append(vc.position[rows].copy())
            speeds.append([api.vehicle.getSpeed(i) for i in ids])
            commanded.append(vc.last_command_mps.copy())
            v0 = vc.speed[rows[0]]
            a0 = profile.acceleration(k * DT, v0, DT)
            api.vehicle.setSpeed("t.0", float(max(v0 + a0 * DT, 0.0)))
    finally:
        api.removeStepListener(listener_id)
        api.close()

    sumo_p = np.array(positions)
    ref = simulate_convoys([TrainParams()] * 3, ControllerParams(), dt_s=DT, duration_s=DURATION)
    ref_p = ref.columns["position"]
    assert sumo_p.shape == ref_p.shape
    err = np.abs((sumo_p - sumo_p[0]) - (ref_p - ref_p[0]))
    assert err[:, 0].max() < 1e-6  # the leader is the same by construction
    assert err[:, 1:].max() < 0.01, f"max follower position error {err[:, 1:].max():.4f} m"
    print(f"max follower position error SUMO vs standalone: {err[:, 1:].max():.2e} m")
    # SUMO applies the commanded speed exactly in the next step; the logged speed is SUMO's.
    speeds = np.array(speeds)
    commanded = np.array(commanded)
    np.testing.assert_allclose(speeds[1:, 1:], commanded[:-1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(np.array(speeds)[:, 1:], ref.columns["speed"][:, 1:], atol=1e-3)
