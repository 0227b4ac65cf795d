"""Bad input: one line naming the file and field, exit code 2, no traceback, nothing finished."""

import re
import subprocess
import sys

import pytest

from vc_traci.cli import main


def run_cli(args, capsys):
    code = main(args)
    err = capsys.readouterr().err.strip()
    return code, err


def edit(path, pattern, repl, count=1):
    text = path.read_text()
    new = re.sub(pattern, repl, text, count=count)
    assert new != text, f"pattern {pattern!r} not found in {path}"
    path.write_text(new)


CASES = {
    "malformed_toml": (
        lambda d: (d / "vc.toml").write_text("[controller\nd0_m = 1"),
        r"vc\.toml: syntax: invalid TOML",
    ),
    "missing_convoys": (
        lambda d: edit(d / "vc.toml", r"(?s)\[convoys\].*?(?=\[\[t2t)", ""),
        r"vc\.toml: convoys: missing",
    ),
    "unknown_train": (
        lambda d: edit(d / "vc.toml", r"id_pattern = .*", 'explicit = [["c00.0", "c99.1"]]'),
        r"vc\.toml: convoys\.explicit\[0\]\[1\]: unknown train id 'c99\.1'",
    ),
    "impossible_d0": (
        lambda d: edit(d / "vc.toml", r"d0_m = 10\.0", "d0_m = -5.0"),
        r"vc\.toml: controller\.d0_m: must be a finite number > 0",
    ),
    "brake_below_sb": (
        lambda d: edit(d / "vc.toml", r"length_m = 100\.0", "length_m = 100.0\nmax_brake = 1.0"),
        r"vc\.toml: train\.max_brake: B = 1\.0",
    ),
    "unknown_key": (
        lambda d: edit(d / "vc.toml", r"\[controller\]", "[controller]\nd0 = 3"),
        r"vc\.toml: controller\.d0: unknown controller parameter",
    ),
    "bad_class_k": (
        lambda d: edit(d / "vc.toml", r'class_k = "\w+"', 'class_k = "cubic"'),
        r"vc\.toml: controller\.class_k: must be one of",
    ),
    "delay_bad_follower": (
        lambda d: edit(d / "vc.toml", r'follower = "c03\.1"', 'follower = "c03.0"'),
        r"vc\.toml: t2t\.delays\[0\]\.follower: 'c03\.0' is not a follower",
    ),
    "delay_end_before_start": (
        lambda d: edit(d / "vc.toml", r"end_s = 1020\.0", "end_s = 900.0"),
        r"vc\.toml: t2t\.delays\[0\]\.end_s: must be >",
    ),
    "missing_sumocfg": (
        lambda d: (d / "metro.sumocfg").unlink(),
        r"vc\.toml: sumocfg: file not found",
    ),
    "missing_net": (
        lambda d: (d / "metro.net.xml").unlink(),
        r"metro\.sumocfg: net-file: file not found",
    ),
    "malformed_routes": (
        lambda d: (d / "metro.rou.xml").write_text("<routes><vehicle"),
        r"metro\.rou\.xml: xml: malformed XML",
    ),
    "other_route": (
        lambda d: (
            edit(
                d / "metro.rou.xml",
                r'(<vehicle id="c00\.1"[^>]*?)route="line"',
                r'\1route="short"',
                1,
            )
            or edit(
                d / "metro.rou.xml",
                r"(<route id=\"line\")",
                '<route id="short" edges="e00_S01 e01"/>\n    \\1',
            )
        ),
        r"convoys\[0\]\[1\]: follower 'c00\.1' is on another route",
    ),
    "non_rail": (
        lambda d: (
            edit(
                d / "metro.rou.xml",
                r"(<vehicle id=\"c00\.0\")",
                '<vType id="bus" vClass="bus"/>\n    \\1',
            )
            or edit(d / "metro.rou.xml", r'(<vehicle id="c00\.1" )type="metro"', r'\1type="bus"')
        ),
        r"convoys\[0\]\[1\]: 'c00\.1' is not a rail vehicle",
    ),
    # --- issue 8: strict configuration everywhere ---------------------------------------
    # 1. [t2t] and its delays of the wrong shape
    "t2t_delays_not_array": (
        lambda d: edit(d / "vc.toml", r"(?s)\[\[t2t\.delays\]\].*", "[t2t]\ndelays = 5\n"),
        r"vc\.toml: t2t\.delays: must be an array of tables",
    ),
    "t2t_not_table": (
        lambda d: (
            edit(d / "vc.toml", r"(?s)\[\[t2t\.delays\]\].*", "")
            or edit(d / "vc.toml", r"sumocfg = ", "t2t = 5\nsumocfg = ")
        ),
        r"vc\.toml: t2t: must be a table, got 5",
    ),
    "t2t_entry_not_table": (
        lambda d: edit(d / "vc.toml", r"(?s)\[\[t2t\.delays\]\].*", "[t2t]\ndelays = [1]\n"),
        r"vc\.toml: t2t\.delays\[0\]: must be a table",
    ),
    # 2. wrong types, NaN/inf and huge values in every table
    "delay_follower_array": (
        lambda d: edit(d / "vc.toml", r'follower = "c03\.1"', 'follower = ["c03.1"]'),
        r"vc\.toml: t2t\.delays\[0\]\.follower: must be a string, got \['c03\.1'\] \(an array\)",
    ),
    "delay_tau_string": (
        lambda d: edit(d / "vc.toml", r"tau_s = 0\.4", 'tau_s = "0.4"'),
        r"vc\.toml: t2t\.delays\[0\]\.tau_s: must be a finite number, got '0\.4' \(a string\)",
    ),
    "delay_start_boolean": (
        lambda d: edit(d / "vc.toml", r"start_s = 950\.0", "start_s = true"),
        r"vc\.toml: t2t\.delays\[0\]\.start_s: must be a finite number, got True",
    ),
    "delay_huge_integer": (
        lambda d: edit(d / "vc.toml", r"end_s = 1020\.0", "end_s = 99999999999999999999999"),
        r"vc\.toml: t2t\.delays\[0\]\.end_s: must be at most 1e\+12 in magnitude",
    ),
    "controller_huge_integer": (
        lambda d: edit(d / "vc.toml", r"d0_m = 10\.0", "d0_m = 99999999999999999999999"),
        r"vc\.toml: controller\.d0_m: must be at most 1e\+12 in magnitude",
    ),
    "controller_gain_huge_integer": (
        lambda d: edit(
            d / "vc.toml", r"\[controller\]", "[controller]\nclass_k_gain = 10000000000000000000000"
        ),
        r"vc\.toml: controller\.class_k_gain: must be at most 1e\+12 in magnitude",
    ),
    "controller_backend_array": (
        lambda d: edit(d / "vc.toml", r'backend = "exact"', 'backend = ["exact"]'),
        r"vc\.toml: controller\.backend: must be a string, got \['exact'\] \(an array\)",
    ),
    "train_huge_integer": (
        lambda d: edit(d / "vc.toml", r"mass_kg = 383000\.0", "mass_kg = 99999999999999999999999"),
        r"vc\.toml: train\.mass_kg: must be at most 1e\+12 in magnitude",
    ),
    "trains_vtype_nan": (
        lambda d: edit(
            d / "vc.toml", r"\[convoys\]", "[trains.metro]\nemergency_brake = nan\n\n[convoys]"
        ),
        r"vc\.toml: trains\.metro\.emergency_brake: must be a finite number, got nan",
    ),
    "station_policy_number": (
        lambda d: edit(d / "vc.toml", r"sumocfg = ", "station_policy = 5\nsumocfg = "),
        r"vc\.toml: station_policy: must be a string, got 5 \(an integer\)",
    ),
    # 3. [convoys] vtypes
    "convoys_vtypes_number": (
        lambda d: edit(d / "vc.toml", r"(id_pattern = .*)", "\\1\nvtypes = 5"),
        r"vc\.toml: convoys\.vtypes: must be an array of strings, got 5",
    ),
    "convoys_vtypes_unknown": (
        lambda d: edit(d / "vc.toml", r"(id_pattern = .*)", '\\1\nvtypes = ["tram"]'),
        r"vc\.toml: convoys\.vtypes\[0\]: no vehicle has vType 'tram' \(vTypes in use: "
        r"\['metro'\]\)",
    ),
    # 4. files that are not UTF-8, folders, bad encodings
    "toml_not_utf8": (
        lambda d: (d / "vc.toml").write_bytes((d / "vc.toml").read_bytes() + b"\n# \xff\xfe\n"),
        r"vc\.toml: encoding: not UTF-8 \(byte 0xff",
    ),
    "toml_is_folder": (
        lambda d: (d / "vc.toml").unlink() or (d / "vc.toml").mkdir(),
        r"vc\.toml: file: is a folder, not a TOML file",
    ),
    "routes_is_folder": (
        lambda d: (d / "metro.rou.xml").unlink() or (d / "metro.rou.xml").mkdir(),
        r"metro\.sumocfg: route-files: is a folder, not a file: .*metro\.rou\.xml",
    ),
    "routes_unknown_encoding": (
        lambda d: edit(d / "metro.rou.xml", r'encoding="UTF-8"', 'encoding="no-such-codec"'),
        r"metro\.rou\.xml: xml: bad encoding \(unknown encoding: no-such-codec\)",
    ),
    "net_not_utf8": (
        lambda d: (d / "metro.net.xml").write_bytes(
            (d / "metro.net.xml").read_bytes().replace(b"<net ", b"<!-- \xff\xfe --><net ", 1)
        ),
        r"metro\.net\.xml: xml: malformed XML \(not well-formed",
    ),
    "sumocfg_is_folder": (
        lambda d: edit(d / "vc.toml", r'sumocfg = "metro\.sumocfg"', 'sumocfg = "."'),
        r"vc\.toml: sumocfg: is a folder, not a file",
    ),
    # 5. convoy members with a non-numeric depart
    "leader_depart_triggered": (
        lambda d: edit(
            d / "metro.rou.xml", r'(id="c00\.0" [^>]*?)depart="0"', r'\1depart="triggered"'
        ),
        r"vc\.toml: convoys\[0\]\[0\]: 'c00\.0' departs at 'triggered' \(.*metro\.rou\.xml\): "
        r"convoy members need a numeric depart time",
    ),
    "follower_depart_split": (
        lambda d: edit(
            d / "metro.rou.xml", r'(id="c01\.2" [^>]*?)depart="300"', r'\1depart="split"'
        ),
        r"vc\.toml: convoys\[1\]\[2\]: 'c01\.2' departs at 'split'",
    ),
    # 7. a net that is not a SUMO network (libsumo segfaulted), a route file with another root
    "net_without_edges": (
        lambda d: (d / "metro.net.xml").write_text("<net/>"),
        r"metro\.net\.xml: net: no <edge> with a <lane>: not a SUMO network",
    ),
    "net_wrong_root": (
        lambda d: (d / "metro.net.xml").write_text(
            "<routes><edge id='a'><lane id='a_0'/></edge></routes>"
        ),
        r"metro\.net\.xml: xml: root element is <routes>, not a SUMO <net>",
    ),
    "routes_wrong_root": (
        lambda d: (
            edit(d / "metro.rou.xml", r"<routes ", "<additional ")
            or edit(d / "metro.rou.xml", r"</routes>", "</additional>")
        ),
        r"metro\.rou\.xml: xml: root element is <additional>, expected <routes>",
    ),
    # 8. unknown keys in every table
    "t2t_delay_typo": (
        lambda d: edit(d / "vc.toml", r"\[\[t2t\.delays\]\]", "[[t2t.delay]]"),
        r"vc\.toml: t2t\.delay: unknown key \(known: \['delays'\]\)",
    ),
    "delay_unknown_key": (
        lambda d: edit(d / "vc.toml", r"tau_s = 0\.4", "tau = 0.4\ntau_s = 0.4"),
        r"vc\.toml: t2t\.delays\[0\]\.tau: unknown key \(known: \['end_s', 'follower', 'start_s', "
        r"'tau_s'\]\)",
    ),
    "convoys_vtype_typo": (
        lambda d: edit(d / "vc.toml", r"(id_pattern = .*)", '\\1\nvtype = ["metro"]'),
        r"vc\.toml: convoys\.vtype: unknown key \(known: \['explicit', 'id_pattern', 'vtypes'\]\)",
    ),
    # 9. [trains.<vType>] no vehicle uses
    "trains_unused_vtype": (
        lambda d: edit(
            d / "vc.toml", r"\[convoys\]", "[trains.metro_short]\nlength_m = 80.0\n\n[convoys]"
        ),
        r"vc\.toml: trains\.metro_short: no vehicle has vType 'metro_short' \(vTypes in use: "
        r"\['metro'\]\)",
    ),
    # 10. followers that depart before, or are placed ahead of, their predecessor
    "follower_departs_first": (
        lambda d: edit(d / "metro.rou.xml", r'(id="c00\.0" [^>]*?)depart="0"', r'\1depart="5"'),
        r"vc\.toml: convoys\[0\]\[1\]: follower 'c00\.1' departs at 0 s, before its predecessor "
        r"'c00\.0' \(5 s\)",
    ),
    "follower_overlaps_predecessor": (
        lambda d: edit(
            d / "metro.rou.xml", r'(id="c00\.1" [^>]*?)departPos="330"', r'\1departPos="400"'
        ),
        r"vc\.toml: convoys\[0\]\[1\]: follower 'c00\.1' \(insertionChecks='none'\) departs at "
        r"departPos 400 m, not behind the rear of its predecessor 'c00\.0' \(departPos 440 m, "
        r"length 100 m\)",
    ),
    "follower_ahead_with_insertion_checks": (
        lambda d: edit(
            d / "metro.rou.xml",
            r'(id="c00\.1" [^>]*?)departPos="330"(.*?) insertionChecks="none"',
            r'\1departPos="450"\2',
        ),
        r"vc\.toml: convoys\[0\]\[1\]: follower 'c00\.1' departs at departPos 450 m, ahead of its "
        r"predecessor",
    ),
    "follower_on_later_edge": (
        lambda d: edit(d / "metro.rou.xml", r'(id="c00\.1" )', r'\1departEdge="1" '),
        r"vc\.toml: convoys\[0\]\[1\]: follower 'c00\.1' starts on route edge 1, ahead of its "
        r"predecessor 'c00\.0' \(edge 0\)",
    ),
    # 11. delay times: finite, tau >= 0, within 1e9 s
    "delay_tau_inf": (
        lambda d: edit(d / "vc.toml", r"tau_s = 0\.4", "tau_s = inf"),
        r"vc\.toml: t2t\.delays\[0\]\.tau_s: must be a finite number, got inf",
    ),
    "delay_end_huge": (
        lambda d: edit(d / "vc.toml", r"end_s = 1020\.0", "end_s = 1e10"),
        r"vc\.toml: t2t\.delays\[0\]\.end_s: must be <= 1e\+09, got 1e\+10",
    ),
    # 13. SUMO-driven leaders braking harder than their followers' RBD assumes; lengths
    "leader_emergency_decel_above_eb": (
        lambda d: edit(d / "metro.rou.xml", r'emergencyDecel="1\.8"', 'emergencyDecel="3.0"'),
        r"vc\.toml: train\.emergency_brake: EB = 1\.8 m/s\^2 is below emergencyDecel = 3 m/s\^2 of "
        r"SUMO vType 'metro' \(metro\.rou\.xml\) that drives convoy leader 'c00\.0': its "
        r"followers' "
        r"RBD \(6\) would not hold; set emergency_brake >= 3 or lower the vType's emergencyDecel",
    ),
    "leader_decel_above_emergency_decel": (
        lambda d: edit(d / "metro.rou.xml", r'decel="1\.5"', 'decel="2.0"'),
        r"metro\.rou\.xml: vType\['metro'\]\.decel: decel = 2 m/s\^2 is above emergencyDecel = "
        r"1\.8",
    ),
    "leader_decel_above_eb_per_vtype": (
        lambda d: edit(
            d / "vc.toml",
            r"\[convoys\]",
            "[trains.metro]\nemergency_brake = 1.6\nservice_brake = 1.2\n\n[convoys]",
        ),
        r"vc\.toml: trains\.metro\.emergency_brake: EB = 1\.6 m/s\^2 is below emergencyDecel = "
        r"1\.8",
    ),
    "leader_default_emergency_decel": (
        # no decel/emergencyDecel on a non-Rail subway: SUMO's defaults 4.5 / 9.0 m/s^2
        lambda d: edit(
            d / "metro.rou.xml",
            r'decel="1\.5" emergencyDecel="1\.8" (.*?)carFollowModel="Rail" ',
            r"\1",
        ),
        r"vc\.toml: train\.emergency_brake: EB = 1\.8 m/s\^2 is below emergencyDecel = 9 m/s\^2 of "
        r"SUMO vType 'metro'",
    ),
    "vtype_length_mismatch": (
        lambda d: edit(d / "metro.rou.xml", r'length="100"', 'length="90"'),
        r"vc\.toml: train\.length_m: 100 m but SUMO vType 'metro' \(metro\.rou\.xml\) of convoy "
        r"member 'c00\.0' is 90 m long",
    ),
    "vtype_distribution": (
        lambda d: (
            edit(
                d / "metro.rou.xml",
                r"(<route id=\"line\")",
                '<vTypeDistribution id="mix" vTypes="metro"/>\n    \\1',
            )
            or edit(d / "metro.rou.xml", r'(<vehicle id="c00\.1" )type="metro"', r'\1type="mix"')
        ),
        r"vc\.toml: convoys\[0\]\[1\]: 'c00\.1' has vType 'mix', a vTypeDistribution",
    ),
    "vtype_bad_decel": (
        lambda d: edit(d / "metro.rou.xml", r'decel="1\.5"', 'decel="fast"'),
        r"metro\.rou\.xml: vType\['metro'\]\.decel: must be a number > 0, got 'fast'",
    ),
    "vtype_unknown_train_type": (
        lambda d: edit(d / "metro.rou.xml", r'trainType="custom"', 'trainType="maglev"'),
        r"metro\.rou\.xml: vType\['metro'\]\.trainType: unknown trainType 'maglev'",
    ),
    # 14. more of the same kind
    "step_length_huge": (
        lambda d: edit(d / "vc.toml", r"step_length_s = 0\.1", "step_length_s = 1e6"),
        r"vc\.toml: step_length_s: must be <= 5, got 1e\+06",
    ),
    "step_length_below_sumo_resolution": (
        lambda d: edit(d / "vc.toml", r"step_length_s = 0\.1", "step_length_s = 0.0005"),
        r"vc\.toml: step_length_s: must be >= 0\.001, got 0\.0005",
    ),
    "step_length_not_whole_ms": (
        lambda d: edit(d / "vc.toml", r"step_length_s = 0\.1", "step_length_s = 0.0125"),
        r"vc\.toml: step_length_s: must be a multiple of 0\.001 s \(SUMO rounds it\), got 0\.0125",
    ),
    "too_many_steps": (
        lambda d: edit(
            d / "vc.toml", r"step_length_s = 0\.1", "step_length_s = 0.001\nend_s = 1e5"
        ),
        r"vc\.toml: step_length_s: end_s / step_length_s = 1e\+08 steps, more than 1e\+07",
    ),
    "end_huge": (
        lambda d: edit(d / "vc.toml", r"step_length_s = 0\.1", "step_length_s = 0.1\nend_s = 1e10"),
        r"vc\.toml: end_s: must be <= 1e\+09, got 1e\+10",
    ),
    "trajectory_every_huge": (
        lambda d: edit(d / "vc.toml", r"trajectory_every_s = 1\.0", "trajectory_every_s = 1e10"),
        r"vc\.toml: trajectory_every_s: must be <= 1e\+09",
    ),
    "id_pattern_number": (
        lambda d: edit(d / "vc.toml", r"id_pattern = .*", "id_pattern = 5"),
        r"vc\.toml: convoys\.id_pattern: must be a string, got 5 \(an integer\)",
    ),
    "explicit_empty": (
        lambda d: (
            edit(d / "vc.toml", r"id_pattern = .*", "explicit = []")
            or edit(d / "vc.toml", r"(?s)\[\[t2t\.delays\]\].*", "")
        ),
        r"vc\.toml: convoys\.explicit: must be a non-empty array of arrays of train ids, got \[\]",
    ),
    "explicit_duplicate_member": (
        lambda d: (
            edit(d / "vc.toml", r"id_pattern = .*", 'explicit = [["c00.0", "c00.1", "c00.0"]]')
            or edit(d / "vc.toml", r"(?s)\[\[t2t\.delays\]\].*", "")
        ),
        r"vc\.toml: convoys\[0\]\[2\]: train 'c00\.0' is twice in this convoy",
    ),
    "flow_bad_number": (
        lambda d: edit(
            d / "metro.rou.xml",
            r"</routes>",
            '<flow id="f" type="metro" route="line" begin="0" number="many" '
            'period="60"/>\n</routes>',
        ),
        r"metro\.rou\.xml: flow\['f'\]\.number: must be an integer >= 0, got 'many'",
    ),
    "duplicate_vehicle_id": (
        lambda d: edit(d / "metro.rou.xml", r'<vehicle id="c01\.2"', '<vehicle id="c01.1"'),
        r"metro\.rou\.xml: vehicle\['c01\.1'\]: duplicate id",
    ),
    # SUMO refuses it at start; its reason is in its error log, flushed only on close.
    "vehicle_id_with_a_space_at_start": (
        lambda d: edit(d / "metro.rou.xml", r'<vehicle id="c00\.2"', '<vehicle id="c00 2"'),
        r"SUMO could not start: Invalid vehicle id 'c00 2'\. Contains invalid characters",
    ),
    # SUMO refuses to load it and writes its reason to the console only ("Process Error").
    "train_stop_off_its_lane": (
        lambda d: edit(
            d / "metro.add.xml", r'startPos="100" endPos="440"', 'startPos="100" endPos="900"'
        ),
        r"SUMO could not start: Invalid position for trainStop 'S01'",
    ),
    "vehicle_id_with_a_space_later": (  # routes load incrementally: c11 departs at 3300 s
        lambda d: edit(d / "metro.rou.xml", r'<vehicle id="c11\.2"', '<vehicle id="c11 2"'),
        r"SUMO stopped: Invalid vehicle id 'c11 2'\. Contains invalid characters",
    ),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input(case, metro_copy, tmp_path, capsys):
    breaker, message = CASES[case]
    breaker(metro_copy)
    out = tmp_path / "out"
    code, err = run_cli(["run", str(metro_copy), "--out", str(out), "--no-progress"], capsys)
    assert code == 2
    assert len(err.splitlines()) == 1, err
    assert re.search(message, err), err
    assert not (out / "summary.json").exists()


def test_missing_folder_and_config(tmp_path, capsys):
    code, err = run_cli(["run", str(tmp_path / "nope")], capsys)
    assert code == 2 and "no such folder" in err
    code, err = run_cli(["run", str(tmp_path)], capsys)
    assert code == 2 and "vc.toml: file: no vc.toml here" in err


def test_no_traceback_from_the_real_entry_point(metro_copy):
    (metro_copy / "vc.toml").write_text("sumocfg = 3\n[convoys]\nid_pattern='x'")
    proc = subprocess.run(
        [sys.executable, "-m", "vc_traci", "run", str(metro_copy)], capture_output=True, text=True
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert "sumocfg: must be a file name" in proc.stderr


def test_tau_large_but_finite_is_valid(metro_copy):
    """'link down for the rest of the run': a large finite tau is legitimate on load."""
    from vc_traci.config import load_scenario

    edit(metro_copy / "vc.toml", r"tau_s = 0\.4", "tau_s = 1e7")
    edit(metro_copy / "vc.toml", r"end_s = 1020\.0", "end_s = 2e7")
    scenario = load_scenario(metro_copy)
    assert scenario.delays[0].tau_s == 1e7


def test_shipped_scenario_leaders_and_lengths_are_consistent():
    """metro_line_one_way: vType metro (decel 1.5, emergencyDecel 1.8, length 100) matches
    [train]."""
    from vc_traci.config import load_scenario

    s = load_scenario("sumo_scenarios/metro_line_one_way")
    vt = s.vtypes["metro"]
    assert (vt.decel, vt.emergency_decel, vt.length_m) == (1.5, 1.8, 100.0)
    assert vt.emergency_decel <= s.train.emergency_brake


def test_length_checked_on_load_not_at_handover(metro_copy):
    from vc_traci.config import load_scenario
    from vc_traci.errors import ConfigError

    edit(metro_copy / "metro.rou.xml", r'length="100"', 'length="90"')
    with pytest.raises(ConfigError, match=r"train\.length_m"):
        load_scenario(metro_copy)


def test_non_numeric_departs_outside_convoys_are_fine(metro_copy):
    """Only convoy members need numeric departs; other vehicles may be triggered."""
    from vc_traci.config import load_scenario

    edit(
        metro_copy / "metro.rou.xml",
        r"</routes>",
        '<vehicle id="extra" type="metro" route="line" depart="triggered"/>\n</routes>',
    )
    s = load_scenario(metro_copy)
    assert s.vehicles["extra"].depart is None and "extra" not in s.convoy_of
