#!/usr/bin/env python3
"""Mutation check: do the tests fail when the code is wrong?

A curated, data-driven list of single small changes ("mutants") to the control math, the T2T
channel, the SUMO step, the recorder and the metrics. Each mutant is applied alone to a fresh
copy of the repository tree in a temporary folder (the working tree is never touched), then a
chosen subset of the test suite runs there (``pytest -x -q -n 0 -p no:cacheprovider``, with
PYTHONPATH and cwd in the copy and a timeout per mutant). A mutant is *killed* when the tests
fail, *survived* when they pass, *timeout* when they exceed the time limit (killed, but reported
separately) and *error* when it cannot be applied (its snippet is not found exactly once: the
mutant list is out of step with the code).

    python tools/mutation_check.py --jobs 2            # everything; table and kill rate
    python tools/mutation_check.py --list              # the mutants, no run
    python tools/mutation_check.py --only qp-exact-no-fallback ctrl-age-ignored
    python tools/mutation_check.py --json result.json  # also a machine-readable result

Mutants marked ``equivalent="reason"`` cannot change any observable behaviour; they are still
run and reported, and CONTRIBUTING.md lists them with the reason.
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
IGNORE = shutil.ignore_patterns(
    ".git", ".venv", ".ci-venv", "runs", "__pycache__", ".pytest_cache", ".ruff_cache",
    ".hypothesis", "*.egg-info", "build",
)  # fmt: skip
# The snippet check fails in every mutated copy by construction (the mutant's snippet is gone):
# it must not count as a kill.
SNIPPET_TEST = (
    "tests/test_mutation_kills_units.py::test_every_mutant_of_the_mutation_check_still_applies"
)
PYTEST_ARGS = [
    "-x",
    "-q",
    "-n",
    "0",  # one process per mutant: ``--jobs`` runs mutants side by side instead
    "-p",
    "no:cacheprovider",
    "--hypothesis-seed=0",
    "--deselect",
    SNIPPET_TEST,
]
DEFAULT_TIMEOUT_S = 120.0

# --- test subsets -----------------------------------------------------------------------------
# Fast unit tests first: with -x a killed mutant usually stops within a second or two.
UNIT = [
    "tests/test_spacing_reference.py",
    "tests/test_barriers.py",
    "tests/test_train.py",
    "tests/test_speed_limits.py",
    "tests/test_channel.py",
    "tests/test_metrics.py",
    "tests/test_mutation_kills_units.py",
    "tests/test_qp_properties.py",
]
STANDALONE = ["tests/test_paper_case.py", "tests/test_safety_random.py"]
SUMO = [
    "tests/test_mutation_kills_sumo.py",
    "tests/test_sumo_equivalence.py",
    "tests/test_sumo_run.py",
]
CONTROL = UNIT + STANDALONE + ["tests/test_sumo_equivalence.py", "tests/test_kernel.py"]
CHANNEL = UNIT + STANDALONE
PLUGIN = ["tests/test_mutation_kills_units.py", *SUMO]
METRICS = [
    "tests/test_metrics.py",
    "tests/test_mutation_kills_units.py",
    "tests/test_mutation_kills_sumo.py",
    "tests/test_sumo_run.py",
]
STOPPING = ["tests/test_mutation_kills_units.py", "tests/test_compare.py"]

TESTS_FOR_FILE = {
    "vc_traci/control/spacing.py": CONTROL,
    "vc_traci/control/barriers.py": CONTROL,
    "vc_traci/control/discrete_barriers.py": CONTROL,
    "vc_traci/control/qp.py": CONTROL + ["tests/test_numerics.py"],
    "vc_traci/control/reference.py": CONTROL,
    "vc_traci/control/train.py": CONTROL,
    "vc_traci/control/controller.py": CONTROL + ["tests/test_numerics.py"],
    "vc_traci/control/follower_step.py": [
        "tests/test_numerics.py",
        *CONTROL,
        "tests/test_sumo_run.py",
    ],
    "vc_traci/control/speed_limits.py": UNIT + SUMO,
    "vc_traci/control/stopping.py": STOPPING,
    "vc_traci/control/channel.py": CHANNEL + ["tests/test_numerics.py"],
    "vc_traci/sumo/plugin.py": PLUGIN
    + [
        "tests/test_sumo_faults.py",
        "tests/test_sumo_geometry.py",
        "tests/test_sumo_fast_path.py",
        "tests/test_sumo_intruder.py",
    ],
    **{
        f"vc_traci/sumo/{part}.py": PLUGIN
        + [
            "tests/test_sumo_faults.py",
            "tests/test_sumo_geometry.py",
            "tests/test_sumo_fast_path.py",
            "tests/test_sumo_intruder.py",
        ]
        for part in ("fleet", "paths", "authority", "coupling", "stop_plans", "readings")
    },
    "vc_traci/sumo/routes.py": PLUGIN + ["tests/test_sumo_geometry.py"],
    "vc_traci/sumo/recorder.py": METRICS + ["tests/test_sumo_faults.py"],
    "vc_traci/control/kernel.py": CONTROL + ["tests/test_mutation_kills_sumo.py"],
    "vc_traci/sumo/kernels.py": METRICS + ["tests/test_sumo_faults.py", "tests/test_kernel.py"],
    "analysis/metrics.py": METRICS,
}


@dataclass(frozen=True)
class Mutant:
    id: str
    file: str
    original: str  # must occur exactly once in ``file``
    replacement: str
    breaks: str  # what the change breaks
    equivalent: str | None = None  # why it cannot be observed, if it cannot
    tests: tuple[str, ...] | None = None  # overrides TESTS_FOR_FILE

    def test_files(self) -> list[str]:
        return list(self.tests) if self.tests else TESTS_FOR_FILE.get(self.file, UNIT)


SP, BA, DB, QP = (
    "vc_traci/control/spacing.py",
    "vc_traci/control/barriers.py",
    "vc_traci/control/discrete_barriers.py",
    "vc_traci/control/qp.py",
)
RE, TR, SL, ST = (
    "vc_traci/control/reference.py",
    "vc_traci/control/train.py",
    "vc_traci/control/speed_limits.py",
    "vc_traci/control/stopping.py",
)
CH, CT = "vc_traci/control/channel.py", "vc_traci/control/controller.py"
PL, RO, RC = "vc_traci/sumo/plugin.py", "vc_traci/sumo/routes.py", "vc_traci/sumo/recorder.py"
FL, PA, AU = "vc_traci/sumo/fleet.py", "vc_traci/sumo/paths.py", "vc_traci/sumo/authority.py"
CP, RD = "vc_traci/sumo/coupling.py", "vc_traci/sumo/readings.py"
ME = "analysis/metrics.py"
FS = "vc_traci/control/follower_step.py"
KE, RK = "vc_traci/control/kernel.py", "vc_traci/sumo/kernels.py"

# fmt: off
MUTANTS = [
    # --- spacing (4)-(7) ---
    Mutant("gap-no-length", SP, "return pred_position_m - follower_position_m - pred_length_m",
           "return pred_position_m - follower_position_m", "gap (4) without L_{i-1}"),
    Mutant("theta-sign", SP, "v * v / (2.0 * follower_sb) - vp * vp",
           "v * v / (2.0 * follower_sb) + vp * vp", "theta (6) adds the predecessor's term"),
    Mutant("theta-pred-uses-sb", SP, "vp * vp / (2.0 * pred_eb)", "vp * vp / (2.0 * follower_sb)",
           "theta (6) with SB_i for the predecessor"),
    Mutant("safe-gap-no-max", SP, "return np.maximum(theta, 0.0) + d0_m", "return theta + d0_m",
           "safe gap (5) without max(theta, 0)"),
    Mutant("safe-gap-no-d0", SP, "return np.maximum(theta, 0.0) + d0_m",
           "return np.maximum(theta, 0.0)", "safe gap (5) without d0"),
    # --- barriers (15)-(21), class K ---
    Mutant("b1-theta-sign", BA, "return gap_m - braking_difference_m - d0_m",
           "return gap_m + braking_difference_m - d0_m", "b1 (15) adds theta"),
    Mutant("b1-no-d0", BA, "return gap_m - braking_difference_m - d0_m",
           "return gap_m - braking_difference_m", "b1 (15) without d0"),
    Mutant("b2-no-d0", BA, "return gap_m - d0_m", "return gap_m", "b2 (16) without d0"),
    Mutant("alpha-square-linear", BA, "out = b * b", "out = b", "alpha = b instead of b^2"),
    Mutant("alpha-signed-unsigned", BA, "out = b * np.abs(b)", "out = b * b",
           "signed_square loses its sign"),
    Mutant("alpha-gain-ignored", BA, "return out if self.gain == 1.0 else self.gain * out",
           "return out", "class-K gain ignored"),
    Mutant("dalpha-signed-sign", BA, "return 2.0 * self.gain * np.abs(b)",
           "return 2.0 * self.gain * b", "d alpha/db of b|b| without abs"),
    Mutant("dalpha-linear-zero", BA, "np.full_like(np.asarray(b, dtype=float), self.gain)",
           "np.full_like(np.asarray(b, dtype=float), 0.0)", "d alpha/db of k b is 0"),
    Mutant("eq18-resistance-sign", BA, "(resistance_n / msb - 1.0) * follower_speed_mps",
           "(resistance_n / msb + 1.0) * follower_speed_mps", "(18): -1 v_i term sign"),
    Mutant("eq18-pred-term-sign", BA, "(pred_accel_mps2 / pred_emergency_brake + 1.0)",
           "(pred_accel_mps2 / pred_emergency_brake - 1.0)", "(18): (a/EB + 1) v_{i-1} sign"),
    Mutant("eq18-no-alpha", BA, "+ alpha.alpha(b1)\n", "\n", "(18) without alpha(b1)"),
    Mutant("eq18-g-uses-eb", BA, "msb = mass_kg * service_brake",
           "msb = mass_kg * pred_emergency_brake", "(18) scaled by EB_{i-1} instead of SB_i"),
    Mutant("eq18-standstill-always-ok", BA, "np.where(h >= 0.0, np.inf, -np.inf)",
           "np.where(h >= 0.0, np.inf, np.inf)", "(18) at v_i = 0 never fails"),
    Mutant("eq21-rel-speed-sign", BA, "rel_speed = pred_speed_mps - follower_speed_mps",
           "rel_speed = follower_speed_mps - pred_speed_mps", "(21): b2' sign"),
    Mutant("eq21-no-dalpha-term", BA, "pred_accel_mps2 + alpha.dalpha(b2) * rel_speed",
           "pred_accel_mps2", "(21) without alpha'(b2) b2'"),
    Mutant("eq21-psi1-no-alpha", BA, "psi1 = rel_speed + alpha.alpha(b2)", "psi1 = rel_speed",
           "(21): psi1 without alpha(b2)"),
    Mutant("eq21-no-resistance", BA, "return resistance_n + mass_kg * (", "return mass_kg * (",
           "(21) without r/M"),
    # --- discrete barriers ---
    Mutant("worst-case-age-ignored", DB,
           "n = np.rint(np.asarray(age_s) / dt_s) + float(extra_steps)",
           "n = 0.0 * np.asarray(age_s) + float(extra_steps)",
           "worst-case predecessor ignores the packet age"),
    Mutant("worst-case-no-extra-steps", DB,
           "n = np.rint(np.asarray(age_s) / dt_s) + float(extra_steps)",
           "n = np.rint(np.asarray(age_s) / dt_s)", "worst-case predecessor: extra steps dropped"),
    Mutant("worst-case-distance-sum", DB, "dv * k * (k + 1.0) / 2.0", "dv * k * (k - 1.0) / 2.0",
           "worst-case predecessor distance (sum over Euler steps) off"),
    Mutant("worst-case-speed-unclipped", DB, "np.maximum(speed_mps - n * dv, 0.0)",
           "speed_mps - n * dv", "worst-case predecessor rolls backwards"),
    Mutant("worst-case-steps-unclipped", DB, "k = np.minimum(n, np.floor(speed_mps / dv))",
           "k = n", "worst-case predecessor keeps braking distance after standstill"),
    Mutant("discrete-no-km", DB, "lin = dt_s + k_m", "lin = dt_s",
           "discrete RBD bound without its margin term k_m v"),
    Mutant("discrete-no-cm", DB, "c1 = gap_next_free_m + pred_braking_m - d0_m - c_m",
           "c1 = gap_next_free_m + pred_braking_m - d0_m",
           "discrete RBD bound without its margin term c_m"),
    Mutant("discrete-no-pred-braking", DB,
           "c1 = gap_next_free_m + pred_braking_m - d0_m - c_m",
           "c1 = gap_next_free_m - d0_m - c_m", "discrete RBD: predecessor braking distance"),
    Mutant("discrete-km-sign", DB,
           "k_m = (pred_eb - follower_sb) * dt_s / (2.0 * follower_sb)\n    pred_braking_m",
           "k_m = (follower_sb - pred_eb) * dt_s / (2.0 * follower_sb)\n    pred_braking_m",
           "discrete RBD: margin k_m negative"),
    Mutant("discrete-no-tolerance", DB, "BOUNDARY_TOLERANCE_M = 1e-6", "BOUNDARY_TOLERANCE_M = 0.0",
           "a follower exactly on the boundary becomes infeasible by rounding"),
    Mutant("discrete-huge-tolerance", DB, "BOUNDARY_TOLERANCE_M = 1e-6",
           "BOUNDARY_TOLERANCE_M = 1.0", "1 m inside the unsafe set counts as feasible"),
    Mutant("discrete-standstill-no-dt", DB, "np.maximum(c2, 0.0) / dt_s", "np.maximum(c2, 0.0)",
           "discrete b2' >= 0 bound not divided by dt"),
    Mutant("discrete-standstill-no-d0", DB, "c2 = gap_next_free_m - d0_m", "c2 = gap_next_free_m",
           "discrete b2 without d0"),
    Mutant("speed-to-force-no-resistance", DB,
           "resistance_n + mass_kg * (v_next_max_mps - speed_mps) / dt_s",
           "mass_kg * (v_next_max_mps - speed_mps) / dt_s",
           "speed_bound_to_force forgets the resistance"),
    # --- QP (22) ---
    Mutant("qp-mask-strict", QP, "return np.minimum(ub_rbd_n, ub_standstill_n) >= force_min_n",
           "return np.minimum(ub_rbd_n, ub_standstill_n) > force_min_n",
           "feasibility mask: a bound exactly at -M B counts as infeasible"),
    Mutant("qp-mask-no-standstill", QP,
           "return np.minimum(ub_rbd_n, ub_standstill_n) >= force_min_n",
           "return ub_rbd_n >= force_min_n", "feasibility mask ignores (21)"),
    Mutant("qp-exact-no-standstill", QP,
           "upper = np.minimum(np.minimum(force_max_n, ub_rbd_n), ub_standstill_n)\n"
           "        feasible = upper >= force_min_n",
           "upper = np.minimum(force_max_n, ub_rbd_n)\n        feasible = upper >= force_min_n",
           "exact QP ignores (21)"),
    Mutant("qp-exact-no-box", QP,
           "upper = np.minimum(np.minimum(force_max_n, ub_rbd_n), ub_standstill_n)\n"
           "        feasible = upper >= force_min_n",
           "upper = np.minimum(ub_rbd_n, ub_standstill_n)\n        feasible = upper >= force_min_n",
           "exact QP ignores M T",
           equivalent="the only caller (FollowerController.step) saturates u_ref to "
           "[-M B, M T] by (13) with the same box it passes to the QP (the documented "
           "precondition of ExactQP.solve), so min(u_ref, M T, ub) = min(u_ref, ub); the "
           "feasibility flag min(M T, ub) >= -M B equals ub >= -M B since M T > -M B; NaN "
           "data gives NaN either way and the fallback -M B"),
    Mutant("qp-exact-no-fallback", QP, "if not feasible.all():\n            force = np.where(",
           "if False:\n            force = np.where(", "exact QP skips the infeasible fallback"),
    Mutant("qp-osqp-no-fallback", QP,
           "\n        force = np.where(feasible, force, force_min_n)\n        return QPSolution",
           "\n        return QPSolution", "OSQP backend skips the infeasible fallback"),
    Mutant("qp-osqp-failure-all-ok", QP, "feasible = feasible & ok", "feasible = feasible",
           "a failed OSQP solve's inadmissible iterates are applied"),
    Mutant("qp-osqp-rows-not-relaxed", QP,
           "u[cap : cap + n] = np.where(feasible, ub_rbd_n / mass_kg, np.inf)",
           "u[cap : cap + n] = ub_rbd_n / mass_kg",
           "OSQP: an infeasible follower makes the shared problem infeasible"),
    Mutant("qp-osqp-no-standstill", QP,
           "u[2 * cap : 2 * cap + n] = np.where(feasible, ub_standstill_n / mass_kg, np.inf)",
           "u[2 * cap : 2 * cap + n] = np.inf", "OSQP ignores (21)"),
    Mutant("qp-osqp-q-sign", QP,
           "q[:n] = -2.0 * self._cost_weight", "q[:n] = 2.0 * self._cost_weight",
           "OSQP minimises towards -u_ref"),
    Mutant("qp-osqp-p-no-h", QP, "P = sp.diags(np.full(n, 2.0 * self._cost_weight)).tocsc()",
           "P = sp.diags(np.full(n, 2.0)).tocsc()", "OSQP: H in q but not in P"),
    Mutant("slack-mid-uses-hi", QP, "(h * force_ref_n + rho * lo) / (h + rho)",
           "(h * force_ref_n + rho * hi) / (h + rho)", "slack QP: middle piece"),
    Mutant("slack-top-weight", QP, "(h + 2.0 * rho)", "(h + rho)", "slack QP: upper piece"),
    Mutant("slack-no-lower-clip", QP, "return np.minimum(np.maximum(u, force_min_n), force_max_n)",
           "return np.minimum(u, force_max_n)", "slack QP below -M B"),
    # --- reference (11)-(13) ---
    Mutant("eq11-gain", RE, "(2.0 / eps_c_s) * (deviation_m", "(1.0 / eps_c_s) * (deviation_m",
           "(11) with 1/eps_c"),
    Mutant("eq11-rel-speed-sign", RE, "deviation_m + pred_speed_mps - follower_speed_mps",
           "deviation_m - pred_speed_mps + follower_speed_mps", "(11): relative speed sign"),
    Mutant("eq11-no-pred-accel", RE, ") + pred_accel_mps2", ")", "(11) without a_{i-1}"),
    Mutant("eq12-zero-brakes", RE, "np.where(pred_accel_rx_mps2 >= 0.0, 0.0, -service_brake)",
           "np.where(pred_accel_rx_mps2 > 0.0, 0.0, -service_brake)",
           "(12): a_{i-1} = 0 service-brakes"),
    Mutant("eq12-ignored", RE, "return np.where(stale, degraded, nominal_mps2)",
           "return nominal_mps2", "(12) never used"),
    Mutant("eq13-no-resistance", RE, "mass_kg * accel_mps2 + resistance_n",
           "mass_kg * accel_mps2", "(13) does not compensate resistance"),
    Mutant("eq13-no-lower-sat", RE,
           "np.minimum(np.maximum(mass_kg * accel_mps2 + resistance_n, force_min_n), force_max_n)",
           "np.minimum(mass_kg * accel_mps2 + resistance_n, force_max_n)", "(13) below -M B"),
    # --- train (1)-(3) ---
    Mutant("davis-no-v2", TR, "(c0 + speed_mps * (c1 + c2 * speed_mps)) * mass_kg",
           "(c0 + speed_mps * (c1 + c2)) * mass_kg", "Davis (2) without v^2"),
    Mutant("limits-brake-is-sb", TR, "-trains.mass_kg * trains.max_brake",
           "-trains.mass_kg * trains.service_brake", "(3): -M SB instead of -M B"),
    Mutant("limits-traction-is-brake", TR, "trains.mass_kg * trains.max_traction",
           "trains.mass_kg * trains.max_brake", "(3): M B instead of M T"),
    Mutant("dynamics-sign", TR, "(force_n - resistance(speed_mps, trains))",
           "(force_n + resistance(speed_mps, trains))", "(1): resistance pushes"),
    Mutant("euler-rolls-back", TR, "return np.maximum(speed_mps + accel_mps2 * dt_s, 0.0)",
           "return speed_mps + accel_mps2 * dt_s", "Euler step without max(..., 0)"),
    Mutant("euler-explicit", TR, "return position_m + v_new * dt_s, v_new",
           "return position_m + speed_mps * dt_s, v_new", "explicit instead of SUMO's Euler"),
    Mutant("pair-check-equal-ok", TR, "if follower.service_brake >= predecessor.emergency_brake:",
           "if follower.service_brake > predecessor.emergency_brake:", "SB_i = EB_{i-1} accepted"),
    # --- speed limits ---
    Mutant("limits-curve-factor", SL, "(2.0 * np.asarray(decel_mps2))", "np.asarray(decel_mps2)",
           "braking curve with b instead of 2 b"),
    Mutant("limits-ahead-ignored", SL,
           "s = (np.asarray(position_m, dtype=float) + ahead_m)[:, None]",
           "s = np.asarray(position_m, dtype=float)[:, None]",
           "allowed speed ignores the step's own travel"),
    Mutant("limits-behind-apply", SL, "return np.where(self._ends > s, curve, np.inf).min(axis=1)",
           "return curve.min(axis=1)", "limits already passed still apply"),
    Mutant("limits-last-segment-ends", SL, "np.full((len(self.starts_m), 1), np.inf)",
           "np.full((len(self.starts_m), 1), 0.0)", "the last segment ends at 0"),
    Mutant("limit-at-boundary", SL, "idx = np.maximum((self.starts_m <= s).sum(axis=1) - 1, 0)",
           "idx = np.maximum((self.starts_m < s).sum(axis=1) - 1, 0)",
           "limit at a segment's start is the previous one"),
    # --- stopping (sequential policy) ---
    Mutant("stop-curve-factor", ST, "np.sqrt(2.0 * decel_mps2 * np.maximum(remaining_m, 0.0))",
           "np.sqrt(decel_mps2 * np.maximum(remaining_m, 0.0))", "stopping curve with b"),
    Mutant("stop-arrive-moving", ST, "& (position_m > arrive_from) & (speed_mps < AT_REST_MPS)",
           "& (position_m > arrive_from)", "arrival without being at rest"),
    Mutant("stop-no-dwell", ST,
           "self.dwell_until[arrive] = t_s + self.dwell_s[self._rows, k][arrive]",
           "self.dwell_until[arrive] = t_s", "dwell time ignored"),
    Mutant("stop-no-hold", ST, "return np.where(dwelling, -self.decel_mps2, cap)", "return cap",
           "dwelling follower not held at rest"),
    # --- channel (9) ---
    Mutant("ch-tprime-inclusive", CH, "(send_s > self._start + _TIME_EPS)",
           "(send_s >= self._start - _TIME_EPS)", "(9): the packet of t' is delayed too"),
    Mutant("ch-tsecond-early", CH, "(send_s < self._end - _TIME_EPS)",
           "(send_s < self._end - 2.0 * self._tau)", "(9): delays end 2 tau before t''"),
    Mutant("ch-tsecond-inclusive", CH, "(send_s < self._end - _TIME_EPS)",
           "(send_s <= self._end + _TIME_EPS)", "(9): the packet of t'' counts as in the episode",
           equivalent="a packet sent at s = t'' is delivered at min(s + tau, t'') = s, exactly "
           "when it is not delayed; np.maximum.at with the send time leaves it unchanged"),
    Mutant("ch-no-min-tsecond", CH,
           "late = np.minimum(send_s + self._tau[active], self._end[active])",
           "late = send_s + self._tau[active]", "(9): min(s + tau, t'') dropped"),
    Mutant("ch-overlap-last-wins", CH, "np.maximum.at(deliver, self._link[active], late)",
           "deliver[self._link[active]] = late", "overlapping episodes: last, not larger delay"),
    Mutant("ch-episode-link-unchecked", CH, "active &= self._link < n_links", "pass",
           "an episode on a link beyond the channel raises"),
    Mutant("ch-loss-inverted", CH, "deliver[self._rng.random(n_links) < self.loss_probability]",
           "deliver[self._rng.random(n_links) >= self.loss_probability]", "random loss of 1 - p"),
    Mutant("ch-random-delay-range", CH, "self._rng.uniform(0.0, self.tau_max_s, n_links)",
           "self._rng.uniform(0.0, 2.0 * self.tau_max_s, n_links)", "random delays up to 2 tau"),
    Mutant("ch-stale-threshold", CH, "self.stale_after_s = 0.5 * dt_s if",
           "self.stale_after_s = 1.5 * dt_s if", "a one-step-old packet counts as fresh"),
    Mutant("ch-freshest-argmin", CH,
           "row = np.argmax(sent, axis=0)", "row = np.argmin(sent, axis=0)",
           "the follower keeps the oldest, not the freshest packet"),
    Mutant("ch-due-early", CH, "due = self._deliver <= t_s + _TIME_EPS",
           "due = self._deliver <= t_s + self.dt_s", "packets arrive one step early"),
    Mutant("ch-capacity-short", CH, "_TIME_EPS) + 2 if", "_TIME_EPS) + 1 if",
           "ring buffer one packet short for delays that are not whole steps"),
    Mutant("ch-implausible-delivered", CH, "ok = plausible(packet[0], packet[1], packet[2])",
           "ok = np.ones(self.n_links, dtype=bool)", "NaN/inf/invalid packets are delivered"),
    Mutant("ch-plausible-speed", CH, "& (speed_mps <= MAX_PLAUSIBLE_SPEED_MPS)", "",
           "an infinite or huge speed is a plausible packet"),
    Mutant("ch-thinning-off", CH, "if late.any() and self._sends % self.thin == 0:",
           "if late.any():", "long delays overwrite the ring before delivery (no thinning)"),
    # --- controller ---
    Mutant("ctrl-age-ignored", CT, "if age.any():", "if False:",
           "discrete formulation ignores the packet age"),
    Mutant("ctrl-reference-extra-step", CT,
           "rx_position_m, rx_speed_mps, age, self.pred_emergency_brake, dt_s, 0",
           "rx_position_m, rx_speed_mps, age, self.pred_emergency_brake, dt_s, 1",
           "worst case now taken one step ahead"),
    Mutant("ctrl-tau-max-ignored", CT, "stale = age > p.tau_max_s + 0.5 * dt_s",
           "stale = age > 0.5 * dt_s", "(12) for every delay, not only beyond tau_max"),
    Mutant("ctrl-no-eb-cap", CT,
           "force_min = np.maximum(force_min, r - f.mass_kg * f.emergency_brake)",
           "force_min = force_min", "discrete: braking not capped at EB"),
    Mutant("ctrl-no-speed-cap", CT,
           "force_max = np.minimum(np.maximum(cap, floor), self.force_max_n)",
           "force_max = self.force_max_n", "speed-limit cap on traction dropped"),
    Mutant("ctrl-speed-cap-no-sb-floor", CT,
           "floor = np.maximum(force_min, r - f.mass_kg * f.service_brake)", "floor = force_min",
           "speed-limit cap brakes harder than SB"),
    Mutant("ctrl-speed-cap-no-resistance", CT,
           "cap = r + f.mass_kg * (speed_limit_mps - speed_mps) / dt_s",
           "cap = f.mass_kg * (speed_limit_mps - speed_mps) / dt_s",
           "speed-limit cap forgets the resistance"),
    Mutant("ctrl-deviation-no-max", CT, "deviation = np.minimum(b1, b2)", "deviation = b1",
           "deviation (14) without max(theta, 0)"),
    Mutant("ctrl-no-accel-cap", CT, "a_ref = np.minimum(a_ref, accel_cap_mps2)", "a_ref = a_ref",
           "stopping-law cap on the reference ignored"),
    Mutant("ctrl-emergency-at-sb", CT,
           "fallback = np.maximum(force_min, r - f.mass_kg * f.emergency_brake)",
           "fallback = np.maximum(force_min, r - f.mass_kg * f.service_brake)",
           "`emergency` fallback brakes at SB"),
    Mutant("ctrl-full-goes-slack", CT,
           'if sol.feasible.all() or p.infeasible_braking == "full":', "if sol.feasible.all():",
           "`full` infeasible handling takes the slack path"),
    Mutant("ctrl-slack-weight", CT, "p.slack_weight * p.cost_weight,", "p.cost_weight,",
           "slack path: rho = H instead of slack_weight H"),
    Mutant("ctrl-discrete-pred-not-braking", CT,
           "v_next = np.maximum(pred_speed_now_mps - self.pred_emergency_brake * dt_s, 0.0)",
           "v_next = pred_speed_now_mps", "discrete: predecessor not braking through the step"),
    Mutant("ctrl-discrete-free-gap-no-length", CT,
           "free_gap = pred_now_m + v_next * dt_s - position_m - self.pred_length_m",
           "free_gap = pred_now_m + v_next * dt_s - position_m", "discrete: gap without L_{i-1}"),
    # --- SUMO step ---
    Mutant("plugin-no-track-limits", AU,
           "limit = np.minimum(track, self.vc.fleet.follower_max_speed)",
           "limit = self.vc.fleet.follower_max_speed", "the plugin drops the track speed limits"),
    Mutant("plugin-no-vtype-limit", AU,
           "limit = np.minimum(track, self.vc.fleet.follower_max_speed)",
           "limit = track", "the plugin drops the vType's maxSpeed"),
    Mutant("plugin-curve-from-here", AU,
           "track = self.speed_profile.allowed_speed(f_pos, b, f_v * self.vc.dt_s)",
           "track = self.speed_profile.allowed_speed(f_pos, b, 0.0)",
           "braking curves evaluated from before the step (numpy path)"),
    Mutant("kernel-curve-from-here", KE,
           "s = position_m[j] + speed_mps[j] * dt_s", "s = position_m[j]",
           "braking curves evaluated from before the step (compiled path)"),
    Mutant("kernel-jerk-off", KE, "if any_jerk and max_jerk > ride[2]:", "if False:",
           "jerk not recorded (compiled path)"),
    Mutant("kernel-stale-ignored", KE, "if stale:  # (12)", "if False:  # (12)",
           "delay-aware switch (12) never applies (compiled path)"),
    Mutant("kernel-no-emergency-fallback", KE, "if infeasible == 1:", "if False:",
           "infeasible_braking = emergency brakes fully (compiled path)"),
    Mutant("kernel-plausible-speed", KE, "v >= 0.0 and v <= max_v", "v <= max_v",
           "a negative speed packet is delivered (compiled channel)"),
    Mutant("rk-no-creep", RK, "if moving and abs(pos - stop_position_m[i]) > creep_m:",
           "if moving:", "a creep splits a dwell (compiled recorder)"),
    Mutant("rk-pass-time", RK, "pass_s[i] = t_s - dt_s * (1.0 - frac)", "pass_s[i] = t_s",
           "passes not interpolated in time (compiled recorder)"),
    Mutant("plugin-virtual-no-d0", FL, "+ self.vc.scenario.controller.d0_m\n", "\n",
           "virtual predecessor d0 short of the route end: followers never leave"),
    Mutant("fs-infeasible-not-counted", FS,
           "self.infeasible_steps += int(np.count_nonzero(~out.feasible))",
           "self.infeasible_steps += 0", "infeasible steps not counted"),
    Mutant("fs-age-not-passed", FS, "age_s=t_s - rx.sent_s,", "age_s=None,",
           "the packet age does not reach the controller"),
    Mutant("fs-eb-steps-loose", FS, "accel_mps2 < -service_brake - SB_TOLERANCE_MPS2",
           "accel_mps2 < -service_brake - 0.5", "braking beyond SB not counted"),
    Mutant("fs-jerk-off", FS,
           "self.state[2] = max(self.max_jerk_mps3, float(np.nanmax(jerk)))",
           "pass", "jerk not recorded"),
    Mutant("plugin-ghost-stops", RD,
           "p0 + v0 * (self.vc.time_s - t0), self.vc.fleet.virtual_front[left]",
           "-np.inf, self.vc.fleet.virtual_front[left]",
           "a predecessor that left is a stopped train beyond the route end"),
    Mutant("plugin-ghost-no-speed", RD, "v[left], a[left] = v0, 0.0", "v[left], a[left] = 0.0, 0.0",
           "a predecessor that left is assumed at rest"),
    Mutant("plugin-entry-check-off", CP, "if gap < safe - ENTRY_TOLERANCE_M:", "if False:",
           "a follower may enter the network ahead of its predecessor"),
    Mutant("plugin-base-first-edge", FL,
           "self.base_m[vid] = edge_start + api.vehicle.getLanePosition(vid)",
           "self.base_m[vid] = api.vehicle.getLanePosition(vid)",
           "route coordinate wrong for a later departure edge"),
    Mutant("plugin-invalid-kept", RD,
           "speed[invalid] = distance[invalid] = np.nan", "pass",
           "SUMO's invalid value reaches the math", equivalent=None),
    Mutant("plugin-teleports-allowed", PL, "        if value > 0:\n", "        if False:\n",
           "the listener runs in a SUMO that teleports followers"),
    # --- right of way at unsignalled junctions (tests/test_sumo_junctions.py) ---
    Mutant("junction-foes-ignored", AU,
           "for foe in self.vc.io.junction_foes(f, JUNCTION_LOOKAHEAD_M):",
           "for foe in ():", "followers never give way to an approaching foe",
           tests=("tests/test_sumo_junctions.py",)),
    Mutant("junction-occupancy-ignored", AU, "occupancy(lane) > 0.0 for lane in",
           "occupancy(lane) > 1e9 for lane in",
           "followers enter a junction whose crossing lanes a train still occupies",
           tests=("tests/test_sumo_junctions.py",)),
    Mutant("junction-trusts-sumo", AU, "if not v_foe * clear_s > foe_dist:", "if True:",
           "followers with the right of way trust SUMO's trains to give way",
           tests=("tests/test_sumo_junctions.py",)),
    Mutant("junction-commit-while-yielding", AU,
           "if f not in self._yielding and room <", "if room <",
           "a follower giving way goes on once it is about its braking distance away",
           tests=("tests/test_sumo_junctions.py",)),
    # Turnbacks (issue 22): reversal as part of a route, the "train" policy.
    Mutant("reversal-not-released", PA,
           "            if not ahead or ahead[0][0] >= diverge_at[j]:\n                continue",
           "            if True:\n                continue",
           "a follower follows its predecessor into the pocket it reverses in",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("reversal-seen-as-a-move", "vc_traci/sumo/moves.py",
           'if index - 1 in info["reversal_index"] and starts[index - 1] <= was <= starts[index]:',
           "if False:",
           "SUMO's reversal counted as a move by someone else; no turnback is measured",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("coupling-through-a-reversal", PA,
           'if k is None or any(kx <= r < k for r in xi["reversal_index"]):',
           "if k is None:",
           "a train couples behind one that has reversed and is coming back",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("reformed-convoy-dwells-apart", "vc_traci/sumo/holds.py",
           "            plans.own_dwell.discard(f)\n",
           "",
           "a convoy formed again after a turnback dwells train by train once closed up",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("no-handshake", CH,
           "                deliver = np.where(self._handshake, float(t_s), deliver)",
           "                pass",
           "a train coupled while packets run late brakes as for a lost link",
           tests=("tests/test_sumo_turnbacks.py",)),
    # Turnbacks: the "convoy" policy.
    Mutant("convoy-reverses-as-it-arrives", "vc_traci/sumo/turnback.py",
           "            if (\n                readings.road(i) != edge",
           "            if True or (\n                readings.road(i) != edge",
           "followers reverse as they arrive in the pocket (SUMO then holds them in the wrong "
           "order on the lane)",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("convoy-released-before-the-pocket", PA,
           "            if convoy and not reversed_ and turnbacks.reverses_at(f, p, k):",
           "            if False:",
           'under turnback = "convoy" the followers are released before the pocket',
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("pocket-length-unchecked", "vc_traci/config.py",
           "if a in bidi and bidi[a][0] == b and bidi[a][1] + 1e-6 < need:",
           "if False:",
           "a pocket too short for its convoy is not refused on load",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("waiting-trains-not-its-convoy", CP,
           "                nxt = waiting.get(v)",
           "                nxt = None",
           "trains waiting in the pocket count as outsiders: a red there holds the last train",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("leader-out-before-the-last-reverses", "vc_traci/sumo/turnback.py",
           "                if self._others_coming_in(v):",
           "                if False:",
           "a waiting leader leads out while a train still runs into the pocket behind it",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("pocket-check-without-slack", "vc_traci/config.py",
           "STANDING_SLACK_M = 1.0", "STANDING_SLACK_M = 0.0",
           "the load check accepts a pocket its convoy cannot stand wholly on",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("calls-not-in-order", "vc_traci/sumo/stop_plans.py",
           "            k = i + 1\n",
           "            k = 0\n",
           "a station the route passes twice is called at its first occurrence ahead each time",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("junction-waits-for-held-foes", AU,
           "        if not any(s < pos_m for s in signals) or any(",
           "        if True or any(",
           "followers on a branch wait for loop trains held at a red that waits for them",
           tests=("tests/test_sumo_junctions.py",)),
    Mutant("junction-fused-dropped", "vc_traci/sumo/kernels.py",
           "auth[j] = _min(auth[j], junction_m[j])", "auth[j] = auth[j]",
           "the fused step drops the junction authority",
           tests=("tests/test_sumo_junctions.py",)),
    Mutant("junction-none-found", RO, "            if foes:\n", "            if False:\n",
           "no unsignalled conflict is found on any route",
           tests=("tests/test_sumo_junctions.py",)),
    Mutant("plugin-accel-reversed", RD,
           "accel = (self.speed[rows] - self.speed_prev[rows]) / self.vc.dt_s",
           "accel = (self.speed_prev[rows] - self.speed[rows]) / self.vc.dt_s",
           "predecessor accelerations computed with the wrong sign"),
    Mutant("plugin-leader-never-other", AU,
           "other = np.fromiter(map(bool, names), bool, n) & ~coupled",
           "other = np.zeros(n, dtype=bool)",
           "a train between follower and predecessor bounds nothing"),
    Mutant("plugin-red-proceeds", AU,
           "red[wanted] = ~PROCEEDS[", "red[wanted] = PROCEEDS[",
           "many signal pairs: red and green swapped"),
    Mutant("plugin-own-route-unwatched", PA,
           "            self.route_watch.add(f)  # its next read takes the new route's id\n", "",
           "a route the listener sets is not read back where routes cannot change"),
    Mutant("routes-via-limits-dropped", RO, "                    limit_from(s, limit)\n", "",
           "speed limits of junction curves dropped"),
    Mutant("ctrl-no-sb-floor", CT, "a_ref = np.maximum(a_ref, -f.service_brake)",
           "a_ref = a_ref", "nominal service may brake beyond SB"),
    Mutant("ctrl-nan-force", CT, "ok = np.isfinite(force_n)",
           "ok = np.ones_like(force_n, dtype=bool)", "a NaN force is applied"),
    Mutant("plugin-overspeed-vs-vtype", PL,
           "return speed[f] - self.authority.speed_profile.limit_at(self.readings.position[f])",
           "return speed[f] - self.fleet.follower_max_speed", "overspeed against maxSpeed only"),
    Mutant("routes-later-limits-dropped", RO, "if not limits or limits[-1][1] != limit:",
           "if not limits:", "later speed-limit changes along a route dropped"),
    Mutant("routes-limit-vs-first", RO, "if not limits or limits[-1][1] != limit:",
           "if not limits or limits[0][1] != limit:", "a return to the first limit dropped"),
    # --- any SUMO network and the user's loop (issue 21) ---
    Mutant("fleet-removal-unseen", FL, "removed = {v for v in self.ids if v not in known}",
           "removed = set()",
           "a train removed by the user's loop stays in the listener: its next read fails",
           tests=("tests/test_sumo_user_loop.py",)),
    Mutant("init-flow-convoy", "vc_traci/scaffold.py",
           "if len({v.depart for _, v in members}) > 1 or members[0][1].depart is None:",
           "if False:", "init makes a convoy of a flow's vehicles", tests=("tests/test_init.py",)),
    Mutant("run-collisions-teleported", "vc_traci/sumo/runner.py",
           '        args += ["--collision.action", "warn"]\n', "",
           "SUMO's default teleports a colliding train and hides the collision",
           tests=("tests/test_inputs_sumo_accepts.py",)),
    Mutant("metrics-laps-one-cycle", ME,
           'convoys = [f"{c}\\x00{n}" for c, n in zip(labels, lap.reindex(p.index), strict=True)]',
           "convoys = labels", "on a loop every later lap counted inside a convoy's first cycle",
           tests=("tests/test_metrics.py",)),
    Mutant("plugin-foreign-kept", PL, "        self._resend.update(ids)\n", "",
           "a command the listener did not send stays in force",
           tests=("tests/test_sumo_user_loop.py",)),
    Mutant("moves-never-undone", "vc_traci/sumo/moves.py",
           "target = vc.geometry.lane_at(info, expected) if closer else None", "target = None",
           "a user's moveTo that closes a convoy's gap is kept",
           tests=("tests/test_sumo_user_loop.py",)),
    Mutant("moves-undone-always", "vc_traci/sumo/moves.py",
           "closer = (shift > 0.0 and v in fleet.handed_over) or (", "closer = True or (",
           "every move is undone, also those that open a gap",
           tests=("tests/test_sumo_user_loop.py",)),
    Mutant("moves-unseen", RD,
           "        if flags & 4:\n", "        if False:\n",
           "a vehicle moved by someone else goes unseen (its odometer-based position is wrong)",
           tests=("tests/test_sumo_user_loop.py",)),
    Mutant("plugin-foreign-stops-kept", PL,
           "                self.plans.remove_sumo_stops(f)\n", "",
           "a SUMO stop given to a follower overrides its commands",
           tests=("tests/test_sumo_user_loop.py",)),
    Mutant("plugin-foreign-unseen", PL, "foreign = (v != sent) & (sent == sent) & (v == v)",
           "foreign = (v != v)", "commands of the user's loop on followers go unseen",
           tests=("tests/test_sumo_user_loop.py",)),
    Mutant("config-step-default-fixed", "vc_traci/config.py",
           'max(config_schema.default("coupling", "check_every_s"), step_s)',
           'config_schema.default("coupling", "check_every_s")',
           "a step above 1 s refused by a default the file never set",
           tests=("tests/test_inputs_sumo_accepts.py",)),
    Mutant("config-trajectory-default-fixed", "vc_traci/config.py",
           "        every = max(every, step)", "        pass",
           "a step above 1 s refused by the trajectory's default",
           tests=("tests/test_inputs_sumo_accepts.py",)),
    Mutant("config-additionals-refused", "vc_traci/config.py",
           'ADDITIONAL_ROOTS = ("additional", "additionals", "routes")',
           'ADDITIONAL_ROOTS = ("additional", "routes")', "<additionals> files refused",
           tests=("tests/test_inputs_sumo_accepts.py",)),
    Mutant("config-dynamic-eb-unchecked", "vc_traci/config.py",
           '    if coupling.mode == "dynamic":\n        _check_candidate_braking(',
           '    if False:\n        _check_candidate_braking(',
           "dynamic coupling behind a train that brakes harder than EB",
           tests=("tests/test_inputs_sumo_accepts.py",)),
    Mutant("train-pair-error-no-file", "vc_traci/control/train.py",
           "            source,\n        )", "            None,\n        )",
           "an SB >= EB error names no file", tests=("tests/test_inputs_sumo_accepts.py",)),
    # --- recorder ---
    Mutant("rec-margin-best-follower", PL,
           "low, any_low = kernels.extreme(self.rbd_margins(), False)",
           "low, any_low = kernels.extreme(self.rbd_margins(), True)",
           "min RBD margin over the best follower instead of the worst (general path)"),
    Mutant("rec-margin-best-follower-fused", "vc_traci/sumo/kernels.py",
           "            if d < low:\n", "            if d > low or low == np.inf:\n",
           "min RBD margin over the best follower instead of the worst (fused step)"),
    Mutant("rec-overspeed-disabled", RC,
           "self.max_overspeed = max(self.max_overspeed, float(high))",
           "pass", "overspeed check disabled"),
    Mutant("rec-overspeed-best", PL,
           "high, any_high = kernels.extreme(self.overspeed_mps(), True)",
           "high, any_high = kernels.extreme(self.overspeed_mps(), False)",
           "max overspeed over the best follower (general path)"),
    Mutant("rec-overspeed-best-fused", "vc_traci/sumo/kernels.py",
           "            if over > high:\n", "            if over < high or high == -np.inf:\n",
           "max overspeed over the best follower (fused step)",
           tests=("tests/test_sumo_fast_path.py",)),
    Mutant("rec-overlaps-off", RC, "self.overlaps += len(now - self._overlapping)",
           "self.overlaps += 0", "true-gap overlaps not counted"),
    Mutant("rec-platform-check-off", RC, "arrive = stopped & at_platform & ~dwelling",
           "arrive = stopped & ~dwelling", "a stop anywhere counts as a station stop"),
    Mutant("rec-pass-line", RC,
           "self._line = self._end_k + PASS_BEYOND_M", "self._line = self._end_k",
           "passes measured at the platform end, not 1 m beyond"),
    Mutant("rec-pass-no-interpolation", RC, "t - vc.dt_s * (1.0 - frac)", "t",
           "pass time not interpolated"),
    # --- metrics ---
    Mutant("metrics-rate-n", ME, "return 3600.0 * (len(times) - 1) / (times[-1] - times[0])",
           "return 3600.0 * len(times) / (times[-1] - times[0])", "rate with n instead of n - 1"),
    Mutant("metrics-rate-unsorted", ME, "times = np.sort(np.asarray(times, dtype=float))",
           "times = np.asarray(times, dtype=float)", "rate over unsorted times"),
    Mutant("metrics-headway-unsorted", ME, 'passes.sort_values("time", kind="stable").groupby',
           "passes.groupby", "headways of unsorted passes"),
    Mutant("metrics-headway-skip", ME, "for i in range(1, len(g)):", "for i in range(2, len(g)):",
           "first headway of each station dropped"),
    Mutant("metrics-dwell-first", ME, '.drop_duplicates("call", keep="last")',
           '.drop_duplicates("call", keep="first")',
           "dwell is the shortest stop, not the longest"),
    Mutant("metrics-convoy-first-max", ME, 'first = df.groupby("convoy", sort=False)["time"].min()',
           'first = df.groupby("convoy", sort=False)["time"].max()', "convoy leader = last train"),
    Mutant("metrics-window-closed", ME, "counted = leaders.index[:-1]", "counted = leaders.index",
           "window counts the last cycle's convoy too (the biased count)"),
    Mutant("metrics-no-warmup", ME, "leaders = first[(first >= warmup_s) & (first <= end_s)]",
           "leaders = first[first <= end_s]", "warm-up ignored"),
    Mutant("metrics-kind-swapped", ME, '"within" if convoy == previous_convoy else "between"',
           '"between" if convoy == previous_convoy else "within"',
           "within/between headways swapped"),
    Mutant("metrics-bottleneck-max", ME, 'low = min(s["trains_per_h"] for s in pool)',
           'low = max(s["trains_per_h"] for s in pool)', "bottleneck = fastest station"),
    Mutant("metrics-unreliable-pool", ME, 'pool = [s for s in rated if s.get("reliable")] or rated',
           "pool = rated", "bottleneck among unreliable stations too"),
    # Capacity of a line that turns back (tests/test_turnback_capacity.py).
    Mutant("theory-no-legs", "vc_traci/studies/theory.py",
           "    cuts = [i + 1 for i in range(len(edges) - 1) if net.bidi.get(edges[i]) == "
           "edges[i + 1]]",
           "    cuts = []", "the theory ignores the reversal: one leg runs on through the pocket",
           tests=("tests/test_turnback_capacity.py",)),
    Mutant("theory-reverses-at-pocket-end", "vc_traci/studies/theory.py",
           "    return approach.length - x + ph.length_m\n",
           "    return ph.length_m\n",
           "SUMO's trains reverse at the pocket's end in the theory (they do once wholly in it)",
           tests=("tests/test_turnback_capacity.py",)),
    Mutant("theory-runs-the-whole-pocket", "vc_traci/studies/theory.py",
           "        before.leaves_at_m = after.approach_end_m + physics.length_m",
           "        before.leaves_at_m = before.length",
           "a station before a pocket waits for each train to run the whole pocket",
           tests=("tests/test_turnback_capacity.py",)),
    Mutant("convoy-turnback-theory-no-run-out", "vc_traci/studies/theory.py",
           "    x, t, _, _ = run(out, x, None, lambda x, v, t: x[-1] - length >= "
           "out.junction_exit_m, t)",
           "    pass", "the convoy's run out of the pocket is left out of its turnback cycle",
           tests=("tests/test_turnback_capacity.py",)),
    Mutant("saturated-leaders-unchecked", "vc_traci/studies/capacity.py",
           "                    v.attrib.pop(\"insertionChecks\", None)\n            else:",
           "                    pass\n            else:",
           "saturated leaders keep insertionChecks=none: all inserted on top of each other",
           tests=("tests/test_turnback_capacity.py",)),
    Mutant("ties-not-named-by-theory", "vc_traci/studies/compare.py",
           '    if not theory_bottleneck or theory_bottleneck.get("station") not in '
           '(cap.get("tied") or []):',
           "    if True:",
           "tied rates: the turnback (first on a tie) named, not the place that binds",
           tests=("tests/test_turnback_capacity.py",)),
    # Issue 23: VC over each block system, energy.
    Mutant("vc-over-fixed-block-only", "vc_traci/studies/compare.py",
           "            for signalling in vc_signalling if mode == "
           '"virtual_coupling" else (mode,):',
           '            for signalling in ("fixed_block",) if mode == '
           '"virtual_coupling" else (mode,):',
           "compare runs VC over fixed block only (no row of VC over moving block)",
           tests=("tests/test_compare.py",)),
    Mutant("over-block-against-fixed", "vc_traci/studies/compare.py",
           '        base, rate = block.get((r["platforms"], r.get("signalling"))), '
           'r.get("trains_per_h")',
           '        base, rate = block.get((r["platforms"], "fixed_block")), r.get("trains_per_h")',
           "every row's ratio taken against fixed block, not the block system it runs on",
           tests=("tests/test_compare.py",)),
    Mutant("energy-braking-as-traction", "vc_traci/control/train.py",
           "    return np.maximum(step, 0.0), np.maximum(-step, 0.0)",
           "    return np.abs(step), np.maximum(-step, 0.0)",
           "braking work counted as traction too", tests=("tests/test_energy.py",)),
    Mutant("energy-rows-lose-sums", "vc_traci/sumo/energy.py",
           "self._sums = np.array([self._done.get(v, np.zeros(3)) for v in self._ids])",
           "self._sums = np.array([np.zeros(3) for v in self._ids])",
           "a train's energy restarts from 0 whenever another train enters or leaves",
           tests=("tests/test_energy.py",)),
    Mutant("energy-distance-at-old-speed", "vc_traci/sumo/energy.py",
           "np.where(np.isfinite(v[:-1]), v[1:] * self.vc.dt_s, 0.0)",
           "np.where(np.isfinite(v[:-1]), v[:-1] * self.vc.dt_s, 0.0)",
           "the step's distance at the speed before it (SUMO moves at the new one)",
           tests=("tests/test_energy.py",)),
    Mutant("arrival-ignores-holding-band", "vc_traci/control/stopping.py",
           "self.arrive_from_m = np.minimum(near, held)",
           "self.arrive_from_m = near",
           "a follower at rest in the stopping law's holding band never arrives (held for good)",
           tests=("tests/test_mutation_kills_units.py",)),
    Mutant("all-tied-names-a-place", "analysis/metrics.py",
           "everywhere = not saturated and len(tied) > 1 and len(tied) == len(pool)",
           "everywhere = False",
           "a line whose places all tie names one of them as its bottleneck",
           tests=("tests/test_metrics.py",)),
    Mutant("last-in-ignores-the-leaders-dwell", "vc_traci/sumo/turnback.py",
           "if last and self._leader_waits(p):",
           "if last:",
           "the last train in reverses and leads out while its leader still dwells",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("dwell-lost-at-a-reversal", "vc_traci/sumo/recorder.py",
           "            self._end_dwells_beyond(beyond, t)\n"
           "            self._next = self._next + beyond\n"
           "            self._gather()\n\n    def _sample",
           "            self._next = self._next + beyond\n"
           "            self._gather()\n\n    def _sample",
           "a dwell that ends in a reversal (a platform turnback) is not recorded",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("chain-stops-at-a-running-follower", "vc_traci/sumo/turnback.py",
           "                todo.append((f, edge))  # (its own follower may stand first)\n"
           "                continue",
           "                continue",
           "a follower standing in the pocket behind one still running in is not held: SUMO "
           "reverses it before its convoy",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("formed-again-dwells-as-one-at-once", "vc_traci/sumo/holds.py",
           "        self.forming.add(f)\n        self.vc.plans.own_dwell.add(f)",
           "        self.forming.add(f)",
           "a follower formed again after a turnback dwells as one with a leader far ahead: it "
           "runs through the platforms its leader has left",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("leader-leaves-before-a-late-follower", "vc_traci/sumo/holds.py",
           "            return np.inf if not on or pos < call.end_m else -np.inf  # still coming",
           "            return -np.inf  # still coming",
           "a follower still coming when its leader's short dwell ends runs through the platform",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("late-follower-gets-no-dwell", "vc_traci/sumo/holds.py",
           "        return came_s + MIN_DWELL_SHARE * call.dwell_s",
           "        return came_s",
           "a follower that came late leaves with its leader at once, without a dwell",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("leader-never-holds-for-its-convoy", "vc_traci/sumo/holds.py",
           "                continue\n            due[head] = station\n",
           "                continue\n",
           "a convoy formed again never closes up: its leader leaves each platform before its "
           "followers come",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("scissors-platform-signal-lets-trains-onto-the-diamond", "tools/make_two_way.py",
           "    into = {(a, b) for a, b in links if scissors and b in (\"pE1\", \"pE2\", \"pW1\", "
           "\"pW2\")}",
           "    into = set()",
           "a train is let onto a scissors crossover to wait there for its platform",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("release-drops-the-call-it-brakes-for", CP,
           "        reach = pos + v * v / (2.0 * self.vc.fleet.train_of[f].service_brake)\n",
           "        reach = pos + v * v / (2.0 * self.vc.fleet.train_of[f].service_brake) + 1.0\n",
           "a follower released as it brakes for its next call loses that call",
           tests=("tests/test_sumo_turnbacks.py",)),
    Mutant("platform-turnback-theory-without-its-dwell", "vc_traci/studies/theory.py",
           "        t += terminal.dwell_s  # its dwell at the terminal platform",
           "        pass",
           "the theory of a platform turnback leaves out the dwell at the terminal platform",
           tests=("tests/test_turnback_capacity.py",)),
]
# fmt: on


# --- running ----------------------------------------------------------------------------------
def apply(mutant: Mutant, tree: Path) -> str | None:
    """Apply ``mutant`` in ``tree``; an error message if its snippet is not there exactly once."""
    path = tree / mutant.file
    if not path.is_file():
        return f"mutant {mutant.id}: file not found: {mutant.file}"
    text = path.read_text()
    count = text.count(mutant.original)
    if count == 0:
        return f"mutant {mutant.id}: snippet not found in {mutant.file}"
    if count > 1:
        return f"mutant {mutant.id}: snippet occurs {count} times in {mutant.file} (must be once)"
    path.write_text(text.replace(mutant.original, mutant.replacement))
    return None


def check_snippets(mutants) -> list[str]:
    """Errors for mutants whose snippet is not exactly once in the current code."""
    errors = []
    for m in mutants:
        path = ROOT / m.file
        count = path.read_text().count(m.original) if path.is_file() else 0
        if count != 1:
            errors.append(
                f"mutant {m.id}: snippet not found in {m.file}"
                if count == 0
                else f"mutant {m.id}: snippet occurs {count} times in {m.file} (must be once)"
            )
    return errors


def fresh_copy() -> Path:
    tmp = Path(tempfile.mkdtemp(prefix="mutation-"))
    tree = tmp / "repo"
    shutil.copytree(ROOT, tree, ignore=IGNORE, symlinks=True)
    return tree


def run_tests(tree: Path, test_files: list[str], timeout_s: float) -> tuple[str, float, str]:
    """Run pytest in ``tree``: ('pass' | 'fail' | 'timeout', seconds, output tail)."""
    files = []
    for pattern in test_files:
        found = sorted(glob.glob(str(tree / pattern)))
        files += [str(Path(f).relative_to(tree)) for f in found if f not in files]
    env = dict(os.environ)
    env["PYTHONPATH"] = str(tree) + (
        os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else ""
    )
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    cmd = [sys.executable, "-m", "pytest", *PYTEST_ARGS, *files]
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        cmd,
        cwd=tree,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,  # its own process group: a timeout kills SUMO children too
    )
    try:
        out, _ = proc.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        return "timeout", time.perf_counter() - t0, out[-2000:]
    status = "pass" if proc.returncode == 0 else "fail"
    return status, time.perf_counter() - t0, out[-2000:]


def run_mutant(mutant: Mutant, timeout_s: float) -> dict:
    t0 = time.perf_counter()
    tree = fresh_copy()
    try:
        error = apply(mutant, tree)
        if error:
            return _result(mutant, "error", time.perf_counter() - t0, error)
        outcome, _, tail = run_tests(tree, mutant.test_files(), timeout_s)
        status = {"pass": "survived", "fail": "killed", "timeout": "timeout"}[outcome]
        return _result(
            mutant, status, time.perf_counter() - t0, tail if status == "survived" else ""
        )
    finally:
        shutil.rmtree(tree.parent, ignore_errors=True)


def _result(m: Mutant, status: str, seconds: float, detail: str) -> dict:
    return {
        "id": m.id,
        "file": m.file,
        "status": status,
        "seconds": round(seconds, 2),
        "breaks": m.breaks,
        "equivalent": m.equivalent,
        "detail": detail,
    }


def baseline(mutants, timeout_s: float) -> None:
    """The unmutated copy must import from itself and pass every chosen test file."""
    tree = fresh_copy()
    try:
        env = dict(os.environ, PYTHONPATH=str(tree))
        where = subprocess.run(
            [sys.executable, "-c", "import vc_traci, analysis; print(vc_traci.__file__)"],
            cwd=tree,
            env=env,
            capture_output=True,
            text=True,
        ).stdout.strip()
        if not where.startswith(str(tree)):
            sys.exit(f"baseline: the copy imports vc_traci from {where!r}, not from {tree}")
        files = sorted({f for m in mutants for f in m.test_files()}, key=_test_order)
        outcome, seconds, tail = run_tests(tree, files, timeout_s * 2)
        if outcome != "pass":
            sys.exit(
                f"baseline: the unmutated code does not pass the chosen tests ({outcome}):\n{tail}"
            )
        print(f"baseline: {len(files)} test files pass on the unmutated copy in {seconds:.1f} s")
    finally:
        shutil.rmtree(tree.parent, ignore_errors=True)


def _test_order(f: str) -> int:
    order = UNIT + STANDALONE + SUMO + ["tests/test_compare.py"]
    return order.index(f) if f in order else len(order)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--only", nargs="+", metavar="ID", help="run only these mutants")
    ap.add_argument("--jobs", type=int, default=2, help="mutants in parallel (default 2)")
    ap.add_argument("--list", action="store_true", help="list the mutants and exit")
    ap.add_argument("--json", metavar="FILE", help="write the results as JSON")
    ap.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT_S, help="seconds per mutant")
    ap.add_argument("--no-baseline", action="store_true", help="skip the baseline check")
    args = ap.parse_args(argv)

    ids = [m.id for m in MUTANTS]
    dupes = {i for i in ids if ids.count(i) > 1}
    if dupes:
        sys.exit(f"duplicate mutant ids: {sorted(dupes)}")
    mutants = MUTANTS
    if args.only:
        unknown = sorted(set(args.only) - set(ids))
        if unknown:
            sys.exit(f"unknown mutant ids: {unknown}")
        mutants = [m for m in MUTANTS if m.id in args.only]
    if args.list:
        for m in mutants:
            mark = "  [equivalent]" if m.equivalent else ""
            print(f"{m.id:36} {m.file:30} {m.breaks}{mark}")
        print(f"{len(mutants)} mutants")
        for e in check_snippets(mutants):
            print(e)
        return 0

    for e in check_snippets(mutants):
        print(e)  # reported as 'error' below, never a crash
    if not args.no_baseline:
        baseline([m for m in mutants if not check_snippets([m])] or mutants, args.timeout)
    t0 = time.perf_counter()
    results: list[dict] = []
    with ThreadPoolExecutor(max_workers=max(args.jobs, 1)) as pool:
        futures = [pool.submit(run_mutant, m, args.timeout) for m in mutants]
        for fut in futures:
            r = fut.result()
            results.append(r)
            print(f"  {r['id']:36} {r['status']:9} {r['seconds']:7.1f} s", flush=True)
    wall = time.perf_counter() - t0

    print(f"\n{'id':36} {'file':30} {'status':9} {'seconds':>8}")
    for r in results:
        mark = " (equivalent)" if r["equivalent"] else ""
        print(f"{r['id']:36} {r['file']:30} {r['status']:9} {r['seconds']:8.1f}{mark}")
    counts = {
        s: sum(r["status"] == s for r in results)
        for s in ("killed", "timeout", "survived", "error")
    }
    dead = counts["killed"] + counts["timeout"]
    rate = dead / len(results) if results else 0.0
    print(
        f"\n{len(results)} mutants: {counts['killed']} killed, {counts['timeout']} timeout, "
        f"{counts['survived']} survived, {counts['error']} error; kill rate {100 * rate:.1f} % "
        f"(killed + timeout); {wall:.0f} s with {args.jobs} jobs"
    )
    for r in results:
        if r["status"] == "survived":
            why = f"equivalent: {r['equivalent']}" if r["equivalent"] else "NOT marked equivalent"
            print(f"survivor {r['id']} ({r['file']}): {r['breaks']}; {why}")
        elif r["status"] == "error":
            print(f"error {r['id']}: {r['detail']}")
    if args.json:
        Path(args.json).write_text(
            json.dumps(
                {
                    "mutants": len(results),
                    "counts": counts,
                    "kill_rate": rate,
                    "wall_s": wall,
                    "jobs": args.jobs,
                    "results": results,
                },
                indent=2,
            )  # fmt: skip
        )
    return (
        0
        if counts["error"] == 0
        and all(r["status"] != "survived" or r["equivalent"] for r in results)
        else 1
    )


if __name__ == "__main__":
    sys.exit(main())
