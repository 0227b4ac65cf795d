"""What SUMO does with rail vehicles, and the margins vc_traci keeps around it: the constants
the listener's parts share (SUMO 1.28: src/microsim/cfmodels/MSCFModel_Rail.cpp,
src/microsim/traffic_lights/MSRailSignal.cpp)."""

from __future__ import annotations

import numpy as np

INVALID = -1073741824.0  # SUMO's INVALID_DOUBLE_VALUE (libsumo.INVALID_DOUBLE_VALUE)
SPEED_MODE_COMMANDED = 0  # bits 0-4 off: no safe speed, accel/decel limits, right of way, reds
SPEED_MODE_SUMO = 31  # SUMO's default: safe speed, limits, right of way, signals
STOP_LINE_M = 1.0  # SUMO stops a train this far before a red signal
LEADER_LOOKAHEAD_M = 500.0  # how far ahead a follower looks for trains that are not its own
SUMO_RAIL_FOLLOW_MARGIN_M = 50.0  # MSCFModel_Rail::followSpeed: margin behind a train >= 30 km/h
SPEED_CURVE_FRACTION = 0.9  # braking curves to lower limits at 0.9 SB: slack for the step
RELEASE_MARGIN_M = 30.0  # a diverging follower is released this much before it must brake
# Rail signal states that let a train pass (SUMO: G/g green, O/o off).
PROCEED_STATES = "GgOo"
PROCEEDS = np.zeros(256, dtype=bool)  # by character code
PROCEEDS[[ord(c) for c in PROCEED_STATES]] = True
# SUMO options that would let SUMO teleport a waiting train (a positive value enables them).
TELEPORT_OPTIONS = (
    "time-to-teleport",
    "time-to-teleport.highways",
    "time-to-teleport.bidi",
    "time-to-teleport.railsignal-deadlock",
)


def release_distance_m(speed_mps, service_brake_mps2, dt_s: float):
    """How far ahead [m] a follower must be released to stop at SB before a point: its SB
    braking distance, two steps of travel and ``RELEASE_MARGIN_M`` (vectorised)."""
    return speed_mps**2 / (2.0 * service_brake_mps2) + 2.0 * speed_mps * dt_s + RELEASE_MARGIN_M
