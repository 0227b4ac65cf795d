"""Scenario configuration: a SUMO scenario folder with a ``vc.toml``, validated once on load.

Every problem is a :class:`ConfigError` naming the file and the field. Vehicles, routes and
vTypes are read from the SUMO files themselves (sumocfg -> net, route and additional files), so
convoy membership, departure order and the vTypes' braking and length are checked before SUMO
starts. Nothing unknown is ignored: every table rejects keys it does not know.
"""

from __future__ import annotations

import gzip
import math
import re
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from . import checks, config_schema
from .config_schema import OUTPUT_FORMATS, STATION_POLICIES
from .control.channel import DelayEpisode
from .control.controller import ControllerParams
from .control.train import TrainParams, check_follower_pair
from .errors import ConfigError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

CONFIG_NAME = "vc.toml"
RAIL_CLASSES = frozenset(
    {"rail", "rail_urban", "rail_electric", "rail_fast", "subway", "tram", "cable_car"}
)
# The keys each table accepts: the schema's (config_schema.py, also the reference in
# docs/configuration.md).
_TOP_KEYS = config_schema.names("")
# coupling.turnback = "convoy": a convoy's leader stops this far short of the end of the
# track it reverses on [m] (its followers close up behind it).
POCKET_END_M = 1.0
# ... and its trains stand up to d0 + this apart there [m] (a waiting train stops d0 + 0.5 m
# behind the one ahead; the last one in closes up under the controller to about d0).
STANDING_SLACK_M = 1.0
_CONVOY_KEYS = config_schema.names("convoys")
_T2T_KEYS = config_schema.names("t2t")
_DELAY_KEYS = config_schema.names("t2t.delays")
SUMO_TIME_RESOLUTION_S = 0.001  # SUMO rounds --step-length to whole milliseconds (seen)
MIN_STEP_S, MAX_STEP_S = 0.001, 5.0

# SUMO's defaults for a vType that does not set length, decel or emergencyDecel, read from
# SUMO 1.28 (libsumo.vehicletype.getLength/getDecel/getEmergencyDecel of vTypes with only a
# vClass, or only carFollowModel="Rail" and a trainType). Without the Rail model a vType takes its
# vClass's values, and its default emergencyDecel is max(the vClass's, decel).
VCLASS_DEFAULTS = {  # vClass: (length [m], decel [m/s^2], emergencyDecel [m/s^2])
    "rail": (135.0, 1.3, 5.0),
    "rail_urban": (109.5, 3.0, 7.0),
    "rail_electric": (200.0, 1.3, 5.0),
    "rail_fast": (200.0, 1.3, 5.0),
    "subway": (109.5, 4.5, 9.0),
    "tram": (22.0, 3.0, 7.0),
    "cable_car": (5.0, 4.5, 9.0),
}
# With carFollowModel="Rail" the defaults come from the trainType (default NGT400), whatever the
# vClass, and the default emergencyDecel is decel + 0.3 (seen with decel set and unset).
RAIL_TRAIN_DEFAULTS = {  # trainType: (length [m], decel [m/s^2])
    "NGT400": (200.0, 0.9),
    "NGT400_16": (200.0, 0.9),
    "RB425": (67.5, 1.0),
    "RB628": (46.0, 0.5),
    "ICE1": (358.0, 0.5),
    "ICE3": (200.0, 0.5),
    "REDosto7": (207.0, 0.5),
    "Freight": (512.0, 0.3),
    "MireoPlusB": (46.56, 1.1),
    "MireoPlusH": (46.56, 1.1),
    "custom": (100.0, 1.0),
}
# The root elements SUMO 1.28 loads an additional file with (its XML handlers accept any).
ADDITIONAL_ROOTS = ("additional", "additionals", "routes")
RAIL_EMERGENCY_EXTRA = 0.3  # Rail model: default emergencyDecel = decel + this


@dataclass(frozen=True)
class VTypeInfo:
    """A vType as the SUMO route/additional files declare it, with SUMO's defaults filled in."""

    id: str
    vclass: str
    length_m: float
    decel: float
    emergency_decel: float
    source: str


@dataclass(frozen=True)
class VehicleInfo:
    """A vehicle as the SUMO route files declare it.

    ``depart`` is None when it is not a number (``triggered``, ``begin``, a random flow, ...);
    ``depart_pos`` and ``depart_edge`` are the raw attributes (None when absent).
    """

    id: str
    vtype: str
    vclass: str
    route: tuple[str, ...]
    depart: float | None
    source: str
    depart_raw: str = "0"
    depart_pos: str | None = None
    depart_edge: str | None = None
    insertion_checks: str | None = None
    dwell_s: float = 0.0  # sum of its stops' durations (for the expected end of a run)
    stops: tuple[str, ...] = ()  # the stopping places of its <stop>s, in order


@dataclass(frozen=True)
class DelaySpec:
    """A T2T delay episode (9) on the link predecessor -> ``follower``."""

    follower: str
    start_s: float
    tau_s: float
    end_s: float


@dataclass(frozen=True)
class CouplingParams:
    """How convoys form (``[coupling]``): ``static`` from ``[convoys]``, or ``dynamic``."""

    mode: str = "static"
    min_common_m: float = 1000.0
    range_m: float = 500.0
    check_every_s: float = 1.0
    turnback: str = "train"


@dataclass(frozen=True)
class Scenario:
    folder: Path
    config_file: Path
    sumocfg: Path
    step_length_s: float
    end_s: float | None
    trajectory_every_s: float
    controller: ControllerParams
    train: TrainParams
    convoys: tuple[tuple[str, ...], ...]
    delays: tuple[DelaySpec, ...]
    vehicles: dict[str, VehicleInfo] = field(repr=False)
    station_policy: str = "convoy"
    trains: dict[str, TrainParams] = field(default_factory=dict)  # per vType overrides
    vtypes: dict[str, VTypeInfo] = field(default_factory=dict, repr=False)
    coupling: CouplingParams = field(default_factory=CouplingParams)
    deadlock_after_s: float = 600.0  # no train moved for this long: the run stops (deadlock)
    output_format: str = "parquet"  # the run's tables: "parquet" or "csv"
    regen_efficiency: float = 0.0  # share of the braking work recovered (summary's energy)

    def train_for(self, vtype: str) -> TrainParams:
        """The physics of a vType's trains: ``[trains.<vType>]``, else ``[train]``."""
        return self.trains.get(vtype, self.train)

    @property
    def predecessor(self) -> dict[str, str]:
        """follower id -> predecessor id."""
        return {c[i]: c[i - 1] for c in self.convoys for i in range(1, len(c))}

    @property
    def convoy_names(self) -> list[str]:
        """A name per convoy: the common id prefix of its trains before their last "." (``c03``
        for ``c03.0, c03.1, ...``), else ``convoy<i>``."""
        names = []
        for i, c in enumerate(self.convoys):
            prefix = c[0].rpartition(".")[0]
            same = prefix and all(t.rpartition(".")[0] == prefix for t in c)
            names.append(prefix if same else f"convoy{i:02d}")
        if len(set(names)) < len(names):  # prefixes not unique: number them
            names = [f"convoy{i:02d}" for i in range(len(self.convoys))]
        return names

    @property
    def convoy_of(self) -> dict[str, str]:
        """train id -> convoy name (:attr:`convoy_names`)."""
        return {t: name for name, c in zip(self.convoy_names, self.convoys, strict=True) for t in c}


def _number(data: dict, key: str, source: str, default=None, positive=True, prefix=""):
    """``data[key]`` as a finite number (> 0 if ``positive``); ``default`` when absent."""
    if key not in data:
        if default is None:
            raise ConfigError(f"{prefix}{key}", "missing", source)
        return default
    return checks.number(
        data[key], f"{prefix}{key}", source, lo=0.0 if positive else None, lo_open=True
    )


def _read_toml(path: Path) -> dict:
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise ConfigError("file", "not found", str(path)) from None
    except IsADirectoryError:
        raise ConfigError("file", "is a folder, not a TOML file", str(path)) from None
    except UnicodeDecodeError as err:
        raise ConfigError(
            "encoding",
            f"not UTF-8 (byte {err.object[err.start]:#04x} at offset {err.start})",
            str(path),
        ) from None
    except OSError as err:
        raise ConfigError("file", f"cannot read ({err.strerror or err})", str(path)) from None
    except tomllib.TOMLDecodeError as err:
        raise ConfigError("syntax", f"invalid TOML ({err})", str(path)) from None


def _check_file(path: Path, field_name: str, source: str) -> None:
    if path.is_dir():
        raise ConfigError(field_name, f"is a folder, not a file: {path}", source)
    if not path.is_file():
        raise ConfigError(field_name, f"file not found: {path}", source)


def _open_xml(path: Path):
    with open(path, "rb") as fh:
        gz = fh.read(2) == b"\x1f\x8b"
    return gzip.open(path, "rb") if gz else open(path, "rb")


def _parse_xml(
    path: Path, field_name: str, source: str, roots: tuple[str, ...] | None = None
) -> ET.Element:
    """Parse an XML input of SUMO; ``roots``: the root tags SUMO accepts for it."""
    _check_file(path, field_name, source)
    try:
        with _open_xml(path) as fh:
            root = ET.parse(fh).getroot()
    except ET.ParseError as err:
        raise ConfigError("xml", f"malformed XML ({err})", str(path)) from None
    except (LookupError, UnicodeError) as err:  # unknown or wrong encoding
        raise ConfigError("xml", f"bad encoding ({err})", str(path)) from None
    except (OSError, EOFError) as err:
        raise ConfigError(field_name, f"cannot read {path} ({err})", source) from None
    if roots is not None and root.tag not in roots:
        raise ConfigError(
            "xml", f"root element is <{root.tag}>, expected <{'> or <'.join(roots)}>", str(path)
        )
    return root


def check_net(path: Path, source: str) -> None:
    """A SUMO network: root <net>, at least one <edge> with a <lane> (libsumo dies on less)."""
    _check_file(path, "net-file", source)
    first = True
    try:
        with _open_xml(path) as fh:
            for event, elem in ET.iterparse(fh, events=("start", "end")):
                if first:
                    first = False
                    if elem.tag != "net":
                        raise ConfigError(
                            "xml", f"root element is <{elem.tag}>, not a SUMO <net>", str(path)
                        )
                if event == "end" and elem.tag == "edge":
                    if elem.find("lane") is not None:
                        return
                    elem.clear()
    except ET.ParseError as err:
        raise ConfigError("xml", f"malformed XML ({err})", str(path)) from None
    except (LookupError, UnicodeError) as err:
        raise ConfigError("xml", f"bad encoding ({err})", str(path)) from None
    except (OSError, EOFError) as err:
        raise ConfigError("net-file", f"cannot read {path} ({err})", source) from None
    raise ConfigError("net", "no <edge> with a <lane>: not a SUMO network", str(path))


def read_sumocfg(path: Path, source: str) -> dict[str, list[Path]]:
    """Input files of a .sumocfg: {'net-file': [...], 'route-files': [...], ...}."""
    root = _parse_xml(path, "sumocfg", source, ("configuration", "sumoConfiguration"))
    files: dict[str, list[Path]] = {}
    for key in ("net-file", "route-files", "additional-files"):
        node = root.find(f".//{key}")
        values = node.get("value", "") if node is not None else ""
        files[key] = [path.parent / v.strip() for v in values.split(",") if v.strip()]
    if not files["net-file"]:
        raise ConfigError("net-file", "missing in the sumocfg", str(path))
    if len(files["net-file"]) > 1:
        raise ConfigError("net-file", "give exactly one network file", str(path))
    for key, paths in files.items():
        for p in paths:
            _check_file(p, key, str(path))
    return files


def sumocfg_time(path: Path, key: str) -> float | None:
    """A numeric <time> value of a .sumocfg (``begin``, ``end``, ``step-length``), else None."""
    try:
        node = ET.parse(path).getroot().find(f".//{key}")
        value = float(node.get("value")) if node is not None else None
    except (ET.ParseError, OSError, TypeError, ValueError):
        return None
    return value if value is not None and math.isfinite(value) else None


def parse_time(text: str | None) -> float | None:
    """A SUMO time value (seconds, or [[D:]H:]M:S) as a finite float; None if not a number."""
    if text is None:
        return None
    try:
        parts = [float(p) for p in text.strip().split(":")]
    except ValueError:
        return None
    if not 1 <= len(parts) <= 4:
        return None
    scale = (1.0, 60.0, 3600.0, 86400.0)
    value = sum(p * scale[i] for i, p in enumerate(reversed(parts)))
    return value if math.isfinite(value) else None


def _float_attr(elem: ET.Element, name: str, where: str, source: str) -> float | None:
    text = elem.get(name)
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value) or value <= 0:
        raise ConfigError(f"{where}.{name}", f"must be a number > 0, got {text!r}", source)
    return value


def _vtype_info(vt: ET.Element, source: str) -> VTypeInfo:
    vid = vt.get("id")
    where = f"vType[{vid!r}]"
    vclass = vt.get("vClass", "passenger")
    rail_model = vt.get("carFollowModel") == "Rail"
    if rail_model:
        train_type = vt.get("trainType", "NGT400")
        if train_type not in RAIL_TRAIN_DEFAULTS:
            raise ConfigError(
                f"{where}.trainType",
                f"unknown trainType {train_type!r} (SUMO's: {sorted(RAIL_TRAIN_DEFAULTS)})",
                source,
            )
        d_len, d_decel = RAIL_TRAIN_DEFAULTS[train_type]
    else:
        d_len, d_decel, _ = VCLASS_DEFAULTS.get(vclass, (5.0, 4.5, 9.0))
    length = _float_attr(vt, "length", where, source)
    decel = _float_attr(vt, "decel", where, source)
    emergency = _float_attr(vt, "emergencyDecel", where, source)
    length = d_len if length is None else length
    decel = d_decel if decel is None else decel
    if emergency is None:
        if rail_model:
            emergency = decel + RAIL_EMERGENCY_EXTRA
        else:
            emergency = max(VCLASS_DEFAULTS.get(vclass, (0, 0, 9.0))[2], decel)
    return VTypeInfo(vid, vclass, length, decel, emergency, source)


def read_vtypes(
    files: dict[str, list[Path]], roots=None
) -> tuple[dict[str, VTypeInfo], dict[str, str]]:
    """vTypes of the route/additional files, and the ids of vTypeDistributions (id -> file)."""
    vtypes: dict[str, VTypeInfo] = {
        "DEFAULT_VEHTYPE": VTypeInfo("DEFAULT_VEHTYPE", "passenger", 5.0, 4.5, 9.0, "SUMO"),
        "DEFAULT_RAILTYPE": VTypeInfo("DEFAULT_RAILTYPE", "rail", *VCLASS_DEFAULTS["rail"], "SUMO"),
    }
    distributions: dict[str, str] = {}
    for path, root in roots or _route_roots(files):
        for vt in root.iter("vType"):
            if not vt.get("id"):
                raise ConfigError("vType", "a <vType> without id", str(path))
            vtypes[vt.get("id")] = _vtype_info(vt, str(path))
        for dist in root.iter("vTypeDistribution"):
            if dist.get("id"):
                distributions[dist.get("id")] = str(path)
    return vtypes, distributions


def read_vtype_attributes(files: dict[str, list[Path]], roots=None) -> dict[str, dict[str, str]]:
    """The raw attributes of every <vType> of the route/additional files (id -> attributes)."""
    out: dict[str, dict[str, str]] = {}
    for _, root in roots or _route_roots(files):
        for vt in root.iter("vType"):
            if vt.get("id"):
                out[vt.get("id")] = dict(vt.attrib)
    return out


def _route_roots(files: dict[str, list[Path]]) -> list[tuple[Path, ET.Element]]:
    out = []
    for key, roots in (
        ("additional-files", ADDITIONAL_ROOTS),
        ("route-files", ("routes",)),
    ):
        for p in files[key]:
            out.append((p, _parse_xml(p, key, str(p), roots)))
    return out


def read_vehicles(files: dict[str, list[Path]], roots=None) -> dict[str, VehicleInfo]:
    """Vehicles (and flow vehicles ``flowid.N``) declared in the route/additional files."""
    vclass_of: dict[str, str] = {"DEFAULT_VEHTYPE": "passenger", "DEFAULT_RAILTYPE": "rail"}
    routes: dict[str, tuple[str, ...]] = {}
    roots = roots or _route_roots(files)
    for _, root in roots:
        for vt in root.iter("vType"):
            vclass_of[vt.get("id")] = vt.get("vClass", "passenger")
        for r in root.iter("route"):
            if r.get("id"):
                routes[r.get("id")] = tuple(r.get("edges", "").split())
    vehicles: dict[str, VehicleInfo] = {}

    def add(info: VehicleInfo) -> None:
        if info.id in vehicles:
            raise ConfigError(
                f"vehicle[{info.id!r}]",
                f"duplicate id (also in {vehicles[info.id].source})",
                info.source,
            )
        vehicles[info.id] = info

    for path, root in roots:
        for tag in ("vehicle", "trip", "flow"):
            for v in root.iter(tag):
                vid = v.get("id")
                if not vid:
                    raise ConfigError(tag, f"a <{tag}> without id", str(path))
                child = v.find("route")
                if child is not None:
                    edges = tuple(child.get("edges", "").split())
                else:
                    edges = routes.get(v.get("route", ""), tuple(v.get("edges", "").split()))
                vtype = v.get("type", "DEFAULT_VEHTYPE")
                vclass = vclass_of.get(vtype, "passenger")
                extra = {
                    "depart_pos": v.get("departPos"),
                    "depart_edge": v.get("departEdge"),
                    "insertion_checks": v.get("insertionChecks"),
                    "dwell_s": sum(
                        parse_time(stop.get("duration")) or 0.0 for stop in v.findall("stop")
                    ),
                    "stops": tuple(
                        s.get("busStop") or s.get("trainStop")
                        for s in v.findall("stop")
                        if s.get("busStop") or s.get("trainStop")
                    ),
                }
                if tag != "flow":
                    raw = v.get("depart", "0")
                    add(
                        VehicleInfo(
                            vid, vtype, vclass, edges, parse_time(raw), str(path), raw, **extra
                        )
                    )
                    continue
                number = v.get("number", "0")
                try:
                    n = int(number)
                    if n < 0:
                        raise ValueError
                except ValueError:
                    raise ConfigError(
                        f"flow[{vid!r}].number",
                        f"must be an integer >= 0, got {number!r}",
                        str(path),
                    ) from None
                begin_raw = v.get("begin", "0")
                begin = parse_time(begin_raw)
                period = parse_time(v.get("period"))
                if period is None and v.get("vehsPerHour") is not None:
                    vph = parse_time(v.get("vehsPerHour"))
                    period = 3600.0 / vph if vph else None
                end = parse_time(v.get("end"))
                if period is None and end is not None and begin is not None and n > 0:
                    period = (end - begin) / n
                for k in range(n):
                    fid = f"{vid}.{k}"
                    depart = None if begin is None or period is None else begin + k * period
                    add(
                        VehicleInfo(
                            fid, vtype, vclass, edges, depart, str(path), begin_raw, **extra
                        )
                    )
    return vehicles


def check_sorted_departs(files: dict[str, list[Path]], members: set[str], source: str) -> None:
    """SUMO reads route files incrementally and *ignores* a vehicle that departs before one
    above it ("Route file should be sorted by departure time"): a convoy member must not be one.
    """
    for path in files["route-files"]:
        latest, latest_id = -math.inf, None
        for elem in _parse_xml(path, "route-files", str(path), ("routes",)):
            if elem.tag not in ("vehicle", "trip", "flow"):
                continue
            depart = parse_time(elem.get("begin" if elem.tag == "flow" else "depart", "0"))
            if depart is None:
                continue
            vid = elem.get("id")
            if depart < latest and (
                vid in members or any(m.startswith(f"{vid}.") for m in members)
            ):
                raise ConfigError(
                    f"vehicle[{vid!r}]",
                    f"departs at {depart:g} s after {latest_id!r} departing at {latest:g} s: SUMO "
                    "ignores vehicles of a route file not sorted by departure time; sort it",
                    str(path),
                )
            if depart > latest:
                latest, latest_id = depart, vid


def _check_members(
    convoys: list[tuple[str, ...]],
    vehicles: dict[str, VehicleInfo],
    vtypes: dict[str, VTypeInfo],
    distributions: dict[str, str],
    source: str,
) -> None:
    """Every convoy member: a rail vehicle of a plain vType with a numeric depart; every follower
    on its predecessor's route, departing no earlier and placed behind it."""
    for i, c in enumerate(convoys):
        for j, t in enumerate(c):
            info = vehicles[t]
            name = f"convoys[{i}][{j}]"
            if info.vtype in distributions:
                raise ConfigError(
                    name,
                    f"{t!r} has vType {info.vtype!r}, a vTypeDistribution "
                    f"({distributions[info.vtype]}): convoy members need a plain <vType>",
                    source,
                )
            if info.vtype not in vtypes:
                raise ConfigError(
                    name, f"{t!r} has vType {info.vtype!r}, defined in no route file", source
                )
            if info.vclass not in RAIL_CLASSES:
                raise ConfigError(
                    name,
                    f"{t!r} is not a rail vehicle (vClass {info.vclass!r} of vType "
                    f"{info.vtype!r}; rail classes: {sorted(RAIL_CLASSES)})",
                    source,
                )
            if info.depart is None:
                raise ConfigError(
                    name,
                    f"{t!r} departs at {info.depart_raw!r} ({info.source}): convoy members "
                    "need a numeric depart time",
                    source,
                )
            if j == 0:
                continue
            pred = vehicles[c[j - 1]]
            if info.route != pred.route:
                raise ConfigError(
                    name,
                    f"follower {t!r} is on another route than its predecessor {pred.id!r}",
                    source,
                )
            if info.depart < pred.depart:
                raise ConfigError(
                    name,
                    f"follower {t!r} departs at {info.depart:g} s, before its predecessor "
                    f"{pred.id!r} ({pred.depart:g} s)",
                    source,
                )
            _check_placement(name, info, pred, vtypes[pred.vtype].length_m, source)


def _number_or_none(text: str | None) -> float | None:
    try:
        value = float(text) if text is not None else None
    except ValueError:
        return None
    return value if value is not None and math.isfinite(value) else None


def _check_placement(name, f: VehicleInfo, p: VehicleInfo, pred_length_m, source) -> None:
    """A follower must not start ahead of its predecessor. Only numbers compare: departEdge
    indices, then non-negative departPos on the same depart edge (keywords such as "base",
    "free", "random", "last" and negative positions, counted from the lane's end, pass). A
    follower inserted without SUMO's insertion checks (``insertionChecks`` other than "all")
    must start with its front behind the predecessor's rear; with the checks SUMO waits for
    room, so it may start where the predecessor starts."""
    f_edge, p_edge = _number_or_none(f.depart_edge or "0"), _number_or_none(p.depart_edge or "0")
    if f_edge is None or p_edge is None:
        return
    if f_edge != p_edge:
        if f_edge > p_edge:
            raise ConfigError(
                name,
                f"follower {f.id!r} starts on route edge {f_edge:g}, ahead of its predecessor "
                f"{p.id!r} (edge {p_edge:g})",
                source,
            )
        return
    f_pos, p_pos = _number_or_none(f.depart_pos), _number_or_none(p.depart_pos)
    if f_pos is None or p_pos is None or f_pos < 0 or p_pos < 0:
        return
    unchecked = f.insertion_checks is not None and f.insertion_checks.strip() != "all"
    if unchecked and f_pos > p_pos - pred_length_m + 1e-9:
        raise ConfigError(
            name,
            f"follower {f.id!r} (insertionChecks={f.insertion_checks!r}) departs at departPos "
            f"{f_pos:g} m, not behind the rear of its predecessor {p.id!r} (departPos "
            f"{p_pos:g} m, length {pred_length_m:g} m)",
            source,
        )
    if f_pos > p_pos + 1e-9:
        raise ConfigError(
            name,
            f"follower {f.id!r} departs at departPos {f_pos:g} m, ahead of its predecessor "
            f"{p.id!r} (departPos {p_pos:g} m)",
            source,
        )


def _convoys(
    data, vehicles: dict[str, VehicleInfo], source: str, vtype_ids=None
) -> list[tuple[str, ...]]:
    data = checks.table(data, "convoys", source)
    checks.check_keys(data, _CONVOY_KEYS, "convoys.", source)
    explicit = data.get("explicit")
    pattern = data.get("id_pattern")
    if explicit is None and pattern is None:
        raise ConfigError("convoys", "give 'explicit' (lists of train ids) or 'id_pattern'", source)
    if "vtypes" in data and pattern is None:
        raise ConfigError("convoys.vtypes", "filters id_pattern matches: give id_pattern", source)
    convoys: list[tuple[str, ...]] = []
    if explicit is not None:
        if not isinstance(explicit, list) or not explicit:
            raise ConfigError(
                "convoys.explicit",
                "must be a non-empty array of arrays of train ids, got "
                + checks.describe(explicit),
                source,
            )
        for i, c in enumerate(explicit):
            if not (isinstance(c, list) and all(isinstance(t, str) for t in c)):
                raise ConfigError(
                    f"convoys.explicit[{i}]",
                    f"must be an array of train ids (strings), got {checks.describe(c)}",
                    source,
                )
            for j, t in enumerate(c):
                if t not in vehicles:
                    raise ConfigError(
                        f"convoys.explicit[{i}][{j}]",
                        f"unknown train id {t!r} (not in the route files)",
                        source,
                    )
            convoys.append(tuple(c))
    if pattern is not None:
        checks.string(pattern, "convoys.id_pattern", source)
        try:
            rx = re.compile(pattern)
        except re.error as err:
            raise ConfigError(
                "convoys.id_pattern", f"invalid regular expression ({err})", source
            ) from None
        if not {"convoy", "position"} <= set(rx.groupindex):
            raise ConfigError(
                "convoys.id_pattern",
                "needs named groups (?P<convoy>...) and (?P<position>...)",
                source,
            )
        vtypes = data.get("vtypes")
        if vtypes is not None:
            checks.string_list(vtypes, "convoys.vtypes", source)
            in_use = sorted({v.vtype for v in vehicles.values()})
            for k, vt in enumerate(vtypes):
                if vt not in in_use:
                    raise ConfigError(
                        f"convoys.vtypes[{k}]",
                        f"no vehicle has vType {vt!r} (vTypes in use: {in_use})",
                        source,
                    )
        groups: dict[str, list[tuple[int, str]]] = {}
        for vid, info in vehicles.items():
            m = rx.fullmatch(vid)
            if not m or (vtypes is not None and info.vtype not in vtypes):
                continue
            try:
                position = int(m.group("position"))
            except (TypeError, ValueError):
                raise ConfigError(
                    "convoys.id_pattern", f"position of {vid!r} is not an integer", source
                ) from None
            if m.group("convoy") is None:
                raise ConfigError(
                    "convoys.id_pattern", f"group 'convoy' does not match in {vid!r}", source
                )
            group = groups.setdefault(m.group("convoy"), [])
            for other_pos, other in group:
                if other_pos == position:
                    raise ConfigError(
                        "convoys.id_pattern",
                        f"{vid!r} and {other!r} have the same position {position} in convoy "
                        f"{m.group('convoy')!r}",
                        source,
                    )
            group.append((position, vid))
        if not groups:
            raise ConfigError("convoys.id_pattern", f"matches no vehicle id ({pattern!r})", source)

        def first_depart(g):
            departs = [vehicles[v].depart for _, v in groups[g]]
            return min((d for d in departs if d is not None), default=math.inf)

        for name in sorted(groups, key=first_depart):
            convoys.append(tuple(v for _, v in sorted(groups[name])))
    seen: dict[str, int] = {}
    for i, c in enumerate(convoys):
        if not c:  # one train: a convoy without followers (an independent train)
            raise ConfigError(f"convoys[{i}]", "a convoy needs at least 1 train, got []", source)
        for j, t in enumerate(c):
            if t in seen:
                where = "twice in this convoy" if seen[t] == i else "in two convoys"
                raise ConfigError(f"convoys[{i}][{j}]", f"train {t!r} is {where}", source)
            seen[t] = i
    return convoys


def _check_vtype_physics(
    convoys, vehicles, vtypes: dict[str, VTypeInfo], trains: dict, train: TrainParams, src: str
) -> None:
    """Lengths of every convoy member and braking of every SUMO-driven leader vs vc.toml."""

    def field_of(vtype: str, name: str) -> str:
        return f"trains.{vtype}.{name}" if vtype in trains else f"train.{name}"

    for c in convoys:
        for t in c:
            vt = vtypes[vehicles[t].vtype]
            params = trains.get(vt.id, train)
            if abs(vt.length_m - params.length_m) > 1e-6:
                raise ConfigError(
                    field_of(vt.id, "length_m"),
                    f"{params.length_m:g} m but SUMO vType {vt.id!r} ({Path(vt.source).name}) of "
                    f"convoy member {t!r} is {vt.length_m:g} m long; set them equal",
                    src,
                )
        leader = c[0]
        vt = vtypes[vehicles[leader].vtype]
        eb = trains.get(vt.id, train).emergency_brake
        _check_leader_braking(
            vt, eb, field_of(vt.id, "emergency_brake"), f"convoy leader {leader!r}", src
        )


def _check_leader_braking(vt: VTypeInfo, eb: float, field: str, who: str, src: str) -> None:
    """A SUMO-driven train of vType ``vt`` may brake at its ``decel`` and, when it must, at its
    ``emergencyDecel``: neither may exceed the EB its followers assume (``field``)."""
    file = Path(vt.source).name
    if vt.decel > vt.emergency_decel:
        raise ConfigError(
            f"vType[{vt.id!r}].decel",
            f"decel = {vt.decel:g} m/s^2 is above emergencyDecel = {vt.emergency_decel:g} "
            f"m/s^2 (vType of {who})",
            vt.source,
        )
    for what, value in (("emergencyDecel", vt.emergency_decel), ("decel", vt.decel)):
        if value > eb + 1e-9:
            raise ConfigError(
                field,
                f"EB = {eb:g} m/s^2 is below {what} = {value:g} m/s^2 of SUMO vType "
                f"{vt.id!r} ({file}) that drives {who}: its followers' RBD (6) would not hold; "
                f"set emergency_brake >= {value:g} or lower the vType's {what}",
                src,
            )


def _check_candidate_braking(vehicles, vtypes, trains: dict, train: TrainParams, src: str):
    """Dynamic coupling: any rail vehicle may become a predecessor, so the braking of every
    rail vType in use must fit its train's EB, as a static convoy leader's does."""
    seen = {}
    for vid, v in sorted(vehicles.items()):
        if v.vtype in vtypes and v.vclass in RAIL_CLASSES and v.vtype not in seen:
            seen[v.vtype] = vid
    for vtype, vid in seen.items():
        field = f"trains.{vtype}.emergency_brake" if vtype in trains else "train.emergency_brake"
        who = f'{vid!r}, a possible predecessor under [coupling] mode = "dynamic"'
        _check_leader_braking(
            vtypes[vtype], trains.get(vtype, train).emergency_brake, field, who, src
        )


def read_platforms(roots) -> dict[str, tuple[float, str]]:
    """Length [m] and file of every trainStop/busStop with explicit ``startPos`` and ``endPos``
    (a platform whose length comes from its lane is not checked)."""
    out = {}
    for path, root in roots:
        for stop in root:
            if stop.tag in ("trainStop", "busStop") and stop.get("id"):
                start, end = (
                    _number_or_none(stop.get("startPos")),
                    _number_or_none(stop.get("endPos")),
                )
                if start is not None and end is not None and start >= 0 <= end:
                    out[stop.get("id")] = (end - start, str(path))
    return out


def _coupling(data, step_s: float, src: str) -> CouplingParams:
    """``[coupling]``, validated: mode, and the dynamic mode's distances and period."""
    checks.table(data, "coupling", src)
    checks.check_keys(data, config_schema.names("coupling"), "coupling.", src)

    def get(name):
        return data.get(name, config_schema.default("coupling", name))

    mode = checks.string(get("mode"), "coupling.mode", src, config_schema.COUPLING_MODES)
    common = checks.number(get("min_common_m"), "coupling.min_common_m", src, lo=0.0, hi=1e6)
    reach = checks.number(get("range_m"), "coupling.range_m", src, lo=1.0, hi=1e5)
    # Not written: 1 s, or one step where the step is longer (a default never fails its range).
    every = data.get(
        "check_every_s", max(config_schema.default("coupling", "check_every_s"), step_s)
    )
    every = checks.number(every, "coupling.check_every_s", src, lo=step_s, hi=1e4)
    turnback = checks.string(
        get("turnback"), "coupling.turnback", src, config_schema.TURNBACK_POLICIES
    )
    return CouplingParams(mode, float(common), float(reach), float(every), turnback)


def _check_platforms(convoys, vehicles, trains, train, d0_m: float, platforms, src) -> None:
    """Station policy ``convoy``: the whole convoy, standing d0 apart, fits every platform its
    leader stops at."""
    for i, c in enumerate(convoys):
        lengths = [trains.get(vehicles[t].vtype, train).length_m for t in c]
        need = sum(lengths) + (len(c) - 1) * d0_m
        for station in vehicles[c[0]].stops:
            if station in platforms and platforms[station][0] + 1e-6 < need:
                have, file = platforms[station]
                raise ConfigError(
                    f"convoys[{i}]",
                    f"convoy {list(c)} is {need:g} m long standing d0 = {d0_m:g} m apart but "
                    f"platform {station!r} ({Path(file).name}) is {have:g} m: under "
                    'station_policy = "convoy" the whole convoy stops at the platform; '
                    'lengthen the platform or set station_policy = "sequential"',
                    src,
                )


def read_bidi_edges(path: Path) -> dict[str, tuple[str, float]]:
    """Every edge of the network with a bidi twin: id -> (twin id, its first lane's length [m])
    (the tracks a route may reverse on)."""
    out = {}
    with _open_xml(path) as fh:
        for _, elem in ET.iterparse(fh, events=("end",)):
            if elem.tag == "edge":
                lane = elem.find("lane")
                if elem.get("bidi") and lane is not None and elem.get("function") != "internal":
                    length = _number_or_none(lane.get("length"))
                    if length is not None:
                        out[elem.get("id")] = (elem.get("bidi"), length)
                elem.clear()
    return out


def _check_pockets(convoys, vehicles, trains, train, d0_m: float, bidi, src) -> None:
    """``coupling.turnback = "convoy"``: the whole convoy, standing d0 + STANDING_SLACK_M apart
    behind a leader stopped POCKET_END_M short of the end, fits every track its leader's route
    reverses on."""
    for i, c in enumerate(convoys):
        lengths = [trains.get(vehicles[t].vtype, train).length_m for t in c]
        need = sum(lengths) + (len(c) - 1) * (d0_m + STANDING_SLACK_M) + POCKET_END_M
        route = vehicles[c[0]].route
        for a, b in zip(route, route[1:], strict=False):
            if a in bidi and bidi[a][0] == b and bidi[a][1] + 1e-6 < need:
                raise ConfigError(
                    f"convoys[{i}]",
                    f"convoy {list(c)} needs {need:g} m to turn back as one (its trains "
                    f"{sum(lengths):g} m, d0 + {STANDING_SLACK_M:g} = "
                    f"{d0_m + STANDING_SLACK_M:g} m apart, {POCKET_END_M:g} m short of the end) "
                    f"but the track it reverses on, {a!r}, is {bidi[a][1]:g} m: "
                    'under coupling.turnback = "convoy" the whole convoy stands there to '
                    "reverse; lengthen that track, shorten the convoy or set coupling.turnback "
                    '= "train"',
                    src,
                )


def _prevalidate_params(cls, data: dict, prefix: str, source: str) -> None:
    """Keys, types and magnitudes of a [controller]/[train] table before the dataclass sees
    them; the keys and their types are the schema's."""
    table = "controller" if cls is ControllerParams else "train"
    kinds = {k.name: k.type for k in config_schema.keys(table)}
    what = "controller parameter" if cls is ControllerParams else "train parameter"
    checks.check_keys(data, kinds, prefix, source, what)
    for key, value in data.items():
        if kinds[key] == "string":
            checks.string(value, f"{prefix}{key}", source)
        else:
            checks.number(value, f"{prefix}{key}", source)


def _delays(data: dict, followers: set[str], src: str) -> list[DelaySpec]:
    t2t = checks.table(data.get("t2t", {}), "t2t", src)
    checks.check_keys(t2t, _T2T_KEYS, "t2t.", src)
    entries = t2t.get("delays", [])
    if not isinstance(entries, list):
        raise ConfigError(
            "t2t.delays",
            f"must be an array of tables ([[t2t.delays]]), got {checks.describe(entries)}",
            src,
        )
    delays = []
    for i, d in enumerate(entries):
        prefix = f"t2t.delays[{i}]."
        checks.table(d, f"t2t.delays[{i}]", src)
        checks.check_keys(d, _DELAY_KEYS, prefix, src)
        if "follower" not in d:
            raise ConfigError(f"{prefix}follower", "missing", src)
        follower = checks.string(d["follower"], f"{prefix}follower", src)
        if follower not in followers:
            raise ConfigError(
                f"{prefix}follower", f"{follower!r} is not a follower of any convoy", src
            )
        times = {}
        for k in ("start_s", "tau_s", "end_s"):
            if k not in d:
                raise ConfigError(f"{prefix}{k}", "missing", src)
            lo = 0.0 if k == "tau_s" else -checks.MAX_TIME_S
            hi = None if k == "tau_s" else checks.MAX_TIME_S
            times[k] = checks.number(d[k], f"{prefix}{k}", src, lo=lo, hi=hi)
        spec = DelaySpec(follower, times["start_s"], times["tau_s"], times["end_s"])
        try:
            DelayEpisode(0, spec.start_s, spec.tau_s, spec.end_s)
        except ConfigError as err:
            raise ConfigError(f"{prefix}{err.field}", err.problem, src) from None
        delays.append(spec)
    return delays


# The scenarios shipped with vc_traci: installed with the package, or in the source tree.
SHIPPED_SCENARIOS = next(
    (
        d
        for d in (
            Path(__file__).resolve().parent / "scenarios",
            Path(__file__).resolve().parents[1] / "sumo_scenarios",
        )
        if d.is_dir()
    ),
    Path(__file__).resolve().parents[1] / "sumo_scenarios",
)


def find_scenario(path: str | Path) -> Path:
    """``path`` if it exists, else the scenario of that name shipped with vc_traci
    (``metro_line`` or ``sumo_scenarios/metro_line`` work from any directory); else ``path``
    unchanged, for :func:`load_scenario` to report."""
    path = Path(path)
    if path.exists():
        return path
    for candidate in (SHIPPED_SCENARIOS / path, SHIPPED_SCENARIOS / path.name):
        if path.parts and candidate.exists():
            return candidate
    return path


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate a scenario: its folder, its vc.toml, or its .sumocfg (the vc.toml
    beside it is read, and that sumocfg is used); a scenario shipped with vc_traci also by its
    name (``metro_line_one_way``) from any directory (:func:`find_scenario`)."""
    path = find_scenario(path)
    given_sumocfg = None
    if path.is_dir():
        config_file = path / CONFIG_NAME
    elif path.suffix == ".sumocfg":
        config_file, given_sumocfg = path.parent / CONFIG_NAME, path
    else:
        config_file = path
    if not config_file.exists():
        if not path.exists():
            raise ConfigError("scenario", f"no such folder or file: {path}")
        hint = f"; `python -m vc_traci init {config_file.parent}` writes one"
        raise ConfigError(
            "file", f"no {CONFIG_NAME} here (the VC configuration){hint}", str(config_file)
        )
    src = str(config_file)
    data = _read_toml(config_file)
    checks.check_keys(data, _TOP_KEYS, "", src)
    folder = config_file.parent

    if given_sumocfg is not None:
        sumocfg = given_sumocfg
        _check_file(sumocfg, "sumocfg", src)
    elif "sumocfg" in data:
        if not isinstance(data["sumocfg"], str) or not data["sumocfg"].strip():
            raise ConfigError("sumocfg", "must be a file name", src)
        sumocfg = folder / data["sumocfg"]
        _check_file(sumocfg, "sumocfg", src)
    else:
        found = sorted(p for p in folder.glob("*.sumocfg") if p.is_file())
        if len(found) != 1:
            raise ConfigError(
                "sumocfg", f"give it: found {len(found)} .sumocfg files in {folder}", src
            )
        sumocfg = found[0]
    files = read_sumocfg(sumocfg, src)
    check_net(files["net-file"][0], str(sumocfg))
    roots = _route_roots(files)
    vehicles = read_vehicles(files, roots)
    vtypes, distributions = read_vtypes(files, roots)

    step = checks.number(
        data.get("step_length_s", config_schema.default("", "step_length_s")),
        "step_length_s",
        src,
        lo=MIN_STEP_S,
        hi=MAX_STEP_S,
    )
    ms = step / SUMO_TIME_RESOLUTION_S
    if abs(ms - round(ms)) > 1e-6:
        raise ConfigError(
            "step_length_s",
            f"must be a multiple of {SUMO_TIME_RESOLUTION_S} s (SUMO rounds it), got {step!r}",
            src,
        )
    end = None
    if "end_s" in data:
        end = checks.number(data["end_s"], "end_s", src, lo=0.0, lo_open=True, hi=checks.MAX_TIME_S)
    horizon = end if end is not None else sumocfg_time(sumocfg, "end")
    if horizon is not None and horizon / step > checks.MAX_STEPS:
        what = "end_s" if end is not None else f"the sumocfg's end ({horizon:g} s)"
        raise ConfigError(
            "step_length_s",
            f"{what} / step_length_s = {horizon / step:.3g} steps, more than "
            f"{checks.MAX_STEPS:.0e}",
            src,
        )

    def positive_time(name: str) -> float:
        """A top-level time > 0 and <= MAX_TIME_S [s], or the schema's default."""
        value = data.get(name, config_schema.default("", name))
        return checks.number(value, name, src, lo=0.0, lo_open=True, hi=checks.MAX_TIME_S)

    every = positive_time("trajectory_every_s")
    if "trajectory_every_s" not in data:
        every = max(every, step)  # not written: 1 s, or every step where the step is longer
    if every < step - 1e-12:
        raise ConfigError("trajectory_every_s", f"must be >= step_length_s = {step}", src)
    deadlock_after = positive_time("deadlock_after_s")

    policy = checks.string(
        data.get("station_policy", config_schema.default("", "station_policy")),
        "station_policy",
        src,
        STATION_POLICIES,
    )
    output_format = checks.string(
        data.get("output_format", config_schema.default("", "output_format")),
        "output_format",
        src,
        OUTPUT_FORMATS,
    )
    for name in ("controller", "train", "trains", "convoys", "t2t"):
        if name in data:
            what = "a table of [trains.<vType>] tables" if name == "trains" else "a table"
            checks.table(data[name], name, src, what)
    _prevalidate_params(ControllerParams, data.get("controller", {}), "controller.", src)
    controller = ControllerParams.from_mapping(data.get("controller", {}), src, "controller.")
    _prevalidate_params(TrainParams, data.get("train", {}), "train.", src)
    train = TrainParams.from_mapping(data.get("train", {}), src, "train.")
    check_follower_pair(train, train, "train.", src)
    in_use = sorted({v.vtype for v in vehicles.values()})
    trains = {}
    for vtype, tbl in data.get("trains", {}).items():
        checks.table(tbl, f"trains.{vtype}", src, "a table of train parameters")
        if vtype not in in_use:
            raise ConfigError(
                f"trains.{vtype}", f"no vehicle has vType {vtype!r} (vTypes in use: {in_use})", src
            )
        _prevalidate_params(TrainParams, tbl, f"trains.{vtype}.", src)
        trains[vtype] = TrainParams.from_mapping(
            {**data.get("train", {}), **tbl}, src, f"trains.{vtype}."
        )
        check_follower_pair(trains[vtype], trains[vtype], f"trains.{vtype}.", src)
    coupling = _coupling(data.get("coupling", {}), step, src)
    if "convoys" not in data and coupling.mode != "dynamic":
        raise ConfigError("convoys", "missing: which trains form which convoy", src)
    convoys = _convoys(data["convoys"], vehicles, src) if "convoys" in data else []
    _check_members(convoys, vehicles, vtypes, distributions, src)
    check_sorted_departs(files, {t for c in convoys for t in c}, src)
    for i, c in enumerate(convoys):
        for j in range(1, len(c)):
            check = [trains.get(vehicles[t].vtype, train) for t in (c[j], c[j - 1])]
            try:
                check_follower_pair(check[0], check[1])
            except ConfigError as err:
                raise ConfigError(f"convoys[{i}][{j}]", f"{c[j]!r}: {err.problem}", src) from None
    _check_vtype_physics(convoys, vehicles, vtypes, trains, train, src)
    if coupling.mode == "dynamic":
        _check_candidate_braking(vehicles, vtypes, trains, train, src)
    if coupling.turnback == "convoy":
        if coupling.mode == "dynamic":
            raise ConfigError(
                "coupling.turnback",
                '"convoy" turns back the static convoys of [convoys] as one; under '
                'coupling.mode = "dynamic" convoys form as trains meet: use "train"',
                src,
            )
        _check_pockets(
            convoys,
            vehicles,
            trains,
            train,
            controller.d0_m,
            read_bidi_edges(files["net-file"][0]),
            src,
        )
    if policy == "convoy":
        _check_platforms(
            convoys, vehicles, trains, train, controller.d0_m, read_platforms(roots), src
        )

    followers = {c[i] for c in convoys for i in range(1, len(c))}
    delays = _delays(data, followers, src)

    return Scenario(
        folder,
        config_file,
        sumocfg,
        step,
        end,
        every,
        controller,
        train,
        tuple(convoys),
        tuple(delays),
        vehicles,
        policy,
        trains,
        vtypes,
        coupling,
        deadlock_after,
        output_format,
        checks.number(
            data.get("regen_efficiency", config_schema.default("", "regen_efficiency")),
            "regen_efficiency",
            src,
            lo=0.0,
            hi=1.0,
        ),
    )
