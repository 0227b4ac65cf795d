"""``python -m vc_traci init DIR``: a commented vc.toml for a SUMO scenario folder, from its files.

The train physics of every rail vType in use comes from the vType's attributes (each value says
where it came from), candidate convoys from the vehicle ids (``<convoy>.<position>``) or from
vehicles sharing a route and a depart time; the controller gets the schema's defaults with the
``discrete`` formulation. The text is loaded by :func:`vc_traci.config.load_scenario` before it
is written, and a candidate convoy the loader refuses is left out (commented, with the reason).
"""

from __future__ import annotations

import json
import math
import os
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path

from . import config, config_schema
from .atomic import write_text
from .config_schema import toml_value
from .control.train import PLAUSIBLE, TrainParams, check_follower_pair
from .errors import ConfigError

DEFAULT_MASS_KG = TrainParams().mass_kg
_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")
_DOTTED = re.compile(r"^(?P<convoy>.+)\.(?P<position>\d+)$")
_COMMENT_COLUMN = 29


@dataclass(frozen=True)
class InitResult:
    path: Path
    text: str
    vtypes: tuple[str, ...]
    convoys: tuple[tuple[str, ...], ...]
    convoy_mode: str  # "id_pattern", "explicit" or "none"
    refused: tuple[tuple[tuple[str, ...], str], ...] = ()

    def summary(self) -> str:
        n, m = len(self.vtypes), len(self.convoys)
        how = {"id_pattern": "by id_pattern", "explicit": "explicit lists", "none": "none"}
        text = (
            f"{n} vType{'s' if n != 1 else ''} ({', '.join(self.vtypes)}), "
            f"{m} convoy{'s' if m != 1 else ''} ({how[self.convoy_mode]})"
        )
        if self.refused:
            text += f", {len(self.refused)} candidate(s) left out (see the file)"
        if not self.convoys:
            text += "; edit [convoys] before running"
        return text


def _key(name: str) -> str:
    return name if _BARE_KEY.match(name) else json.dumps(name)


def _line(assignment: str, comment: str = "") -> str:
    if not comment:
        return assignment
    return f"{assignment.ljust(_COMMENT_COLUMN - 1)} # {comment}"


def _derived(x: float) -> str:
    """A derived value to 6 significant digits, as a TOML float."""
    return toml_value(float(f"{x:.6g}"))


def _attr(attrs: dict, name: str, allow_zero: bool = False) -> float | None:
    """A numeric vType attribute, None when absent; ConfigError-free: junk counts as absent."""
    text = attrs.get(name)
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        return None
    ok = math.isfinite(value) and (value >= 0 if allow_zero else value > 0)
    return value if ok else None


def derive_train(info: config.VTypeInfo, attrs: dict) -> tuple[dict, dict, list[str]]:
    """The ``[trains.<vType>]`` values of a vType, a comment per value, and notes.

    Raises ConfigError if the values still fail TrainParams' validation (after clamping)."""
    file = Path(info.source).name
    rail = attrs.get("carFollowModel") == "Rail"
    if rail:
        default_of = f"SUMO's default for trainType {attrs.get('trainType', 'NGT400')}"
    else:
        default_of = f"SUMO's default for vClass {info.vclass}"
    values: dict[str, float] = {}
    notes: dict[str, str] = {}
    extra: list[str] = []

    mass = _attr(attrs, "mass")
    if mass is None:
        values["mass_kg"] = DEFAULT_MASS_KG
        notes["mass_kg"] = f"no `mass` in the vType: Table I's {DEFAULT_MASS_KG:g} kg; set it"
    else:
        values["mass_kg"] = mass
        notes["mass_kg"] = "= mass (Rail model attribute)"
    values["length_m"] = info.length_m
    notes["length_m"] = "= length" if "length" in attrs else f"= length ({default_of})"
    values["service_brake"] = info.decel
    notes["service_brake"] = "SB = decel" if "decel" in attrs else f"SB = decel ({default_of})"
    values["emergency_brake"] = info.emergency_decel
    if "emergencyDecel" in attrs:
        notes["emergency_brake"] = "EB = emergencyDecel"
    elif rail:
        notes["emergency_brake"] = "EB = emergencyDecel (SUMO's Rail default: decel + 0.3)"
    else:
        notes["emergency_brake"] = f"EB = emergencyDecel ({default_of})"
    traction = _attr(attrs, "maxTraction")
    if traction is not None:
        values["max_traction"] = traction * 1000.0 / values["mass_kg"]
        notes["max_traction"] = f"T = maxTraction {attrs['maxTraction']} kN * 1000 / mass"
    else:
        values["max_traction"] = TrainParams().max_traction
        notes["max_traction"] = "T: no maxTraction in the vType, Table I's value"
    table_i = TrainParams()
    for name, attr, unit in (
        ("davis_c0", "resCoef_constant", "kN"),
        ("davis_c1", "resCoef_linear", "kN s/m"),
        ("davis_c2", "resCoef_quadratic", "kN s^2/m^2"),
    ):
        coef = _attr(attrs, attr, allow_zero=True)
        if coef is not None:
            values[name] = coef * 1000.0 / values["mass_kg"]
            notes[name] = f"= {attr} {attrs[attr]} {unit} * 1000 / mass"
        else:
            values[name] = getattr(table_i, name)
            notes[name] = f"no {attr} in the vType: Table I's value"

    for name, (lo, hi) in PLAUSIBLE.items():
        if name in values and not lo <= values[name] <= hi:
            clamped = min(max(values[name], lo), hi)
            notes[name] += f"; clamped from {values[name]:g} to the plausible {lo:g}..{hi:g}"
            values[name] = clamped
    if info.decel > info.emergency_decel:
        extra.append(
            f"vType {info.id!r}: decel {info.decel:g} > emergencyDecel {info.emergency_decel:g}: "
            "SUMO's vType is inconsistent and cannot lead a convoy; fix the vType"
        )
    if values["service_brake"] >= values["emergency_brake"]:
        old = values["service_brake"]
        values["service_brake"] = float(f"{0.9 * values['emergency_brake']:.6g}")
        notes["service_brake"] += (
            f"; lowered from {old:g} to 0.9 EB: SB_i < EB_(i-1) (6) must hold in a convoy of "
            "these trains (a follower planning with weaker brakes is safe)"
        )
    values["max_brake"] = max(values["emergency_brake"], values["service_brake"])
    notes["max_brake"] = "B = max(emergencyDecel, decel)"
    try:
        TrainParams(**values)
    except ConfigError as err:
        raise ConfigError(
            f"vType[{info.id!r}]", f"derived trains.{info.id}.{err.field}: {err.problem}", file
        ) from None
    order = [k.name for k in config_schema.keys("train")]
    return {k: values[k] for k in order}, notes, extra


def _rail_vehicles(vehicles, vtypes, distributions) -> list[config.VehicleInfo]:
    return [
        v
        for v in vehicles.values()
        if v.vclass in config.RAIL_CLASSES and v.vtype in vtypes and v.vtype not in distributions
    ]


def _dotted_groups(rail: list[config.VehicleInfo]) -> dict[str, list[str]] | None:
    """``<convoy>.<position>`` groups (by position) if every rail vehicle's id has that form
    and every group shares a route and a depart time; else None. (The vehicles of a SUMO flow
    are ``<flow>.<n>`` too, but depart a period apart: separate services, not a convoy.)"""
    groups: dict[str, list[tuple[int, config.VehicleInfo]]] = {}
    for v in rail:
        m = _DOTTED.fullmatch(v.id)
        if not m:
            return None
        groups.setdefault(m.group("convoy"), []).append((int(m.group("position")), v))
    out = {}
    for name, members in groups.items():
        members.sort(key=lambda p: p[0])
        if len({v.route for _, v in members}) > 1 or len({p for p, _ in members}) < len(members):
            return None
        if len({v.depart for _, v in members}) > 1 or members[0][1].depart is None:
            return None
        out[name] = [v.id for _, v in members]
    return out or None


def _not_convoys(rail: list[config.VehicleInfo]) -> list[tuple[list[str], str]]:
    """Groups of ``<name>.<n>`` ids that look like convoys but depart at different times (a
    SUMO flow's vehicles): why ``init`` makes no convoy of them."""
    groups: dict[str, list[config.VehicleInfo]] = {}
    for v in rail:
        m = _DOTTED.fullmatch(v.id)
        if m:
            groups.setdefault(m.group("convoy"), []).append(v)
    out = []
    for members in groups.values():
        departs = sorted({v.depart for v in members if v.depart is not None})
        if len(members) > 1 and len(departs) > 1:
            ids = [v.id for v in members]
            gap = min(b - a for a, b in zip(departs, departs[1:], strict=False))
            out.append(
                (
                    ids,
                    f"they depart at different times ({gap:g} s apart or more): separate "
                    "services (a flow), not a convoy",
                )
            )
    return out


def _pattern_for(names) -> str:
    """An id_pattern like metro_line_one_way's (``c\\d+``) when every convoy name is one prefix and
    digits, else any text before the last dot."""
    matches = [re.fullmatch(r"([A-Za-z_]*)\d+", n) for n in names]
    prefixes = {m[1] if m else None for m in matches}
    if len(prefixes) == 1 and None not in prefixes:
        convoy = re.escape(prefixes.pop()) + r"\d+"
    else:
        convoy = r".+"
    return rf"^(?P<convoy>{convoy})\.(?P<position>\d+)$"


def _depart_groups(rail: list[config.VehicleInfo]) -> list[list[str]]:
    """Vehicles with the same route and depart time, the one furthest ahead (departPos
    descending) first; in file order when departPos is not a number."""
    groups: dict[tuple, list[config.VehicleInfo]] = {}
    for v in rail:
        if v.depart is not None:
            groups.setdefault((v.route, v.depart), []).append(v)

    def pos(v):
        try:
            p = float(v.depart_pos) if v.depart_pos is not None else -math.inf
        except ValueError:
            p = -math.inf
        return -p if math.isfinite(p) else math.inf

    out = []
    for _, members in sorted(groups.items(), key=lambda kv: kv[0][1]):
        if len(members) >= 2:
            out.append([v.id for v in sorted(members, key=pos)])
    return out


def _physics_problem(convoy, vehicles, vtypes, trains) -> str | None:
    """Why the loader would refuse this convoy's physics (leader vType vs EB, SB_i < EB_(i-1))."""
    leader = vtypes[vehicles[convoy[0]].vtype]
    eb = trains[leader.id]["emergency_brake"]
    if leader.decel > leader.emergency_decel or max(leader.decel, leader.emergency_decel) > eb:
        return (
            f"leader {convoy[0]!r}: vType {leader.id!r} brakes at decel {leader.decel:g} / "
            f"emergencyDecel {leader.emergency_decel:g}, not within EB {eb:g}"
        )
    for j in range(1, len(convoy)):
        f, p = (TrainParams(**trains[vehicles[t].vtype]) for t in (convoy[j], convoy[j - 1]))
        try:
            check_follower_pair(f, p)
        except ConfigError as err:
            return f"{convoy[j]!r} behind {convoy[j - 1]!r}: {err.problem}"
    return None


def _render(
    folder: Path,
    sumocfg: Path,
    files,
    step: float,
    step_note: str,
    trains: dict,
    notes: dict,
    extra: list[str],
    vtypes,
    mode: str,
    pattern: str | None,
    pattern_vtypes: list[str] | None,
    convoys: list[list[str]],
    refused: list[tuple[list[str], str]],
    vehicles,
) -> str:
    inputs = [p for key in ("route-files", "additional-files") for p in files[key]]
    rel = os.path.relpath(sumocfg, folder)
    out = [
        f"# vc_traci configuration of {folder.name}, written by `python -m vc_traci init` from",
        f"# {rel} and the files it names ({', '.join(p.name for p in inputs)}).",
        "# Units SI. Every key, its unit, default and limits: `python -m vc_traci",
        "# config-reference` (also in docs/configuration.md).",
        _line(f"sumocfg = {json.dumps(rel)}"),
        _line(
            f"step_length_s = {toml_value(step)}", f"SUMO step and control period [s]; {step_note}"
        ),
        _line(
            f"trajectory_every_s = {toml_value(max(1.0, step))}",
            "sampling of the trajectory table [s]",
        ),
        _line("# end_s = 3600.0", "end of the run [s]; default: the sumocfg's end"),
        _line("# deadlock_after_s = 600.0", "stop when no train has moved for this long [s]"),
        _line('# station_policy = "convoy"', 'or "sequential": one train per platform'),
        _line('# output_format = "parquet"', 'or "csv": the format of the run\'s tables'),
        "",
        '[controller]                 # the code\'s defaults, but formulation = "discrete"',
    ]
    for k in config_schema.keys("controller"):
        value = "discrete" if k.name == "formulation" else k.default
        unit = f" [{k.unit}]" if k.unit and k.unit != "1" else ""
        doc = k.doc.replace("`", "").replace("\\|", "|")
        if k.name == "formulation":
            doc = 'RBD kept at every step (docs/safety.md); default "paper": HOCBF (18)/(21)'
        elif k.choices and not all(c in doc for c in k.choices):
            doc += f" ({' | '.join(k.choices)})"
        out.append(_line(f"{k.name} = {toml_value(value)}", f"{doc}{unit}"))
    out += [
        "",
        "# Train physics per vType in use, derived from the SUMO vType (SB = decel, EB =",
        "# emergencyDecel: docs/configuration.md, SB and EB). A vType without a",
        "# [trains.<vType>] table would get [train] (Table I by default); length_m must stay the",
        "# vType's length.",
    ]
    for note in extra:
        out.append(f"# NOTE: {note}")
    for vt_id, values in trains.items():
        vt = vtypes[vt_id]
        out.append("")
        model = "Rail model" if notes[vt_id].get("_rail") else "no Rail model"
        out.append(
            _line(
                f"[trains.{_key(vt_id)}]",
                f"vType {vt_id} ({Path(vt.source).name}): vClass {vt.vclass}, {model}",
            )
        )
        for name, value in values.items():
            exact = name in ("mass_kg", "length_m", "service_brake", "emergency_brake", "max_brake")
            text = toml_value(float(value)) if exact else _derived(value)
            out.append(_line(f"{name} = {text}", notes[vt_id][name]))
    out += ["", "[convoys]" if mode != "none" else "[coupling]"]
    if mode == "id_pattern":
        out += [
            "# Candidate convoys from the vehicle ids <convoy>.<position> (position 0 = leader,",
            "# the train furthest ahead). To change them, rename vehicles, narrow the pattern, or",
            '# replace it by explicit lists: explicit = [["a.0", "a.1"], ...].',
            f"id_pattern = '{pattern}'",
        ]
        if pattern_vtypes:
            out.append(_line(f"vtypes = {json.dumps(pattern_vtypes)}", "only the rail vTypes"))
    elif mode == "explicit":
        out += [
            "# Candidate convoys: vehicles with the same route and depart time, leader first (the",
            "# one furthest ahead: largest departPos). Each inner array is one convoy, at least 2",
            "# trains; delete a line to leave those trains to SUMO, or write your own. Vehicles",
            "# alone stay out.",
            "explicit = [",
        ]
        for c in convoys:
            v = vehicles[c[0]]
            out.append(_line(f"    {json.dumps(c)},", f"depart {v.depart:g} s"))
        out.append("]")
    else:
        out += [
            "# No candidate convoy found (no rail vehicles sharing a route and depart time, and no",
            "# ids <convoy>.<position> that do): trains couple dynamically as they meet on a",
            "# common path (docs/coupling.md). For static convoys, replace this table by",
            "# [convoys] with one of:",
            '# explicit = [["leader", "follower1", "follower2"]]',
            "# id_pattern = '^(?P<convoy>c\\d+)\\.(?P<position>\\d+)$'",
            'mode = "dynamic"',
        ]
    for c, reason in refused:
        if reason.startswith("they depart at different times"):
            out.append(f"# not a convoy: {json.dumps(c)}: {reason}")
        else:
            out.append(f"# left out, the loader refuses {json.dumps(c)}: {reason}")
    follower = convoys[0][1] if convoys else "c00.1"
    out += [
        "",
        "# T2T delay episodes (9) on the link predecessor -> follower; none by default. Example:",
        "# [[t2t.delays]]",
        f"# follower = {json.dumps(follower)}",
        "# start_s = 100.0",
        "# tau_s = 0.4",
        "# end_s = 160.0",
        "",
    ]
    return "\n".join(out)


def _find_sumocfg(folder: Path, sumocfg: str | Path | None) -> Path:
    if sumocfg is not None:
        path = Path(sumocfg)
        if not path.exists() and (folder / path).exists():
            path = folder / path
        if not path.is_file():
            raise ConfigError("--sumocfg", f"not a file: {sumocfg}")
        return path
    found = sorted(p for p in folder.glob("*.sumocfg") if p.is_file())
    if len(found) != 1:
        names = ", ".join(p.name for p in found) or "none"
        raise ConfigError(
            "sumocfg",
            f"found {len(found)} .sumocfg files ({names}); give one with --sumocfg",
            str(folder),
        )
    return found[0]


def _offending_convoy(err: ConfigError, convoys: list[list[str]], mode: str) -> int | None:
    """The candidate convoy a loader error is about: its index in the field, else a convoy
    holding a vehicle id the message quotes."""
    m = re.match(r"^convoys(?:\.explicit)?\[(\d+)\]", err.field)
    if m and mode == "explicit":
        return int(m.group(1))
    ids = set(re.findall(r"'([^']+)'", f"{err.field} {err.problem}"))
    for i, c in enumerate(convoys):
        if ids & set(c):
            return i
    if m:
        return int(m.group(1))
    return None


def init_scenario(
    folder: str | Path, sumocfg: str | Path | None = None, force: bool = False
) -> InitResult:
    """Write ``folder/vc.toml`` for the SUMO scenario in ``folder`` (see the module docstring).

    Refuses (ConfigError) to overwrite an existing vc.toml unless ``force``."""
    folder = Path(folder)
    if not folder.is_dir():
        raise ConfigError("scenario", f"not a folder: {folder}")
    target = folder / config.CONFIG_NAME
    if target.exists() and not force:
        raise ConfigError("file", "exists; --force overwrites it", str(target))
    cfg = _find_sumocfg(folder, sumocfg)
    files = config.read_sumocfg(cfg, str(cfg))
    vehicles = config.read_vehicles(files)
    vtypes, distributions = config.read_vtypes(files)
    attrs = config.read_vtype_attributes(files)

    step = config.sumocfg_time(cfg, "step-length")
    step_note = "the sumocfg's step-length"
    if step is None:
        step, step_note = config_schema.default("", "step_length_s"), "the sumocfg sets none"
    elif (
        not (config.MIN_STEP_S <= step <= config.MAX_STEP_S)
        or abs(step / config.SUMO_TIME_RESOLUTION_S - round(step / config.SUMO_TIME_RESOLUTION_S))
        > 1e-6
    ):
        bad = step
        step = config_schema.default("", "step_length_s")
        step_note = f"the sumocfg's step-length {bad:g} is not usable"

    rail = _rail_vehicles(vehicles, vtypes, distributions)
    if not rail:
        raise ConfigError(
            "vehicles",
            f"no rail vehicle (vClass {sorted(config.RAIL_CLASSES)}) of a plain <vType> in "
            "the route files: nothing to couple",
            str(cfg),
        )
    used = sorted({v.vtype for v in rail})
    trains, notes, extra = {}, {}, []
    for vt in used:
        values, vt_notes, vt_extra = derive_train(vtypes[vt], attrs.get(vt, {}))
        vt_notes["_rail"] = attrs.get(vt, {}).get("carFollowModel") == "Rail"
        trains[vt], notes[vt] = values, vt_notes
        extra += vt_extra

    dotted = _dotted_groups(rail)
    pattern = pattern_vtypes = None
    if dotted is not None:
        convoys = [c for c in dotted.values() if len(c) >= 2]
        convoys.sort(
            key=lambda c: vehicles[c[0]].depart if vehicles[c[0]].depart is not None else math.inf
        )
        if len(convoys) == len(dotted):
            mode, pattern = "id_pattern", _pattern_for(dotted)
            rx = re.compile(pattern)
            if any(rx.fullmatch(v) and vehicles[v].vtype not in used for v in vehicles):
                pattern_vtypes = used
        else:
            mode = "explicit"
    else:
        mode, convoys = "explicit", _depart_groups(rail)
    refused: list[tuple[list[str], str]] = [] if dotted is not None else _not_convoys(rail)
    kept = []
    for c in convoys:
        problem = _physics_problem(c, vehicles, vtypes, trains)
        if problem:
            refused.append((c, problem))
        else:
            kept.append(c)
    if refused and mode == "id_pattern":
        mode = "explicit"
    convoys = kept

    def render() -> str:
        m = mode if convoys else "none"
        return _render(
            folder,
            cfg,
            files,
            step,
            step_note,
            trains,
            notes,
            extra,
            vtypes,
            m,
            pattern,
            pattern_vtypes,
            convoys,
            refused,
            vehicles,
        )

    text = render()
    while convoys:  # the loader must accept it; leave out what it refuses
        fd, tmp = tempfile.mkstemp(prefix=".vc-init.", suffix=".toml", dir=folder)
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(text)
            config.load_scenario(tmp)
            break
        except ConfigError as err:
            i = _offending_convoy(err, convoys, mode)
            if i is None:
                raise ConfigError(
                    "vc.toml", f"the generated file does not load: {err}", str(target)
                ) from None
            refused.append((convoys.pop(i), f"{err.field}: {err.problem}"))
            mode = "explicit"
            text = render()
        finally:
            os.unlink(tmp)
    write_text(target, text)
    return InitResult(
        target,
        text,
        tuple(used),
        tuple(tuple(c) for c in convoys),
        mode if convoys else "none",
        tuple((tuple(c), r) for c, r in refused),
    )
