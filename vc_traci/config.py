"""Scenario configuration: a SUMO scenario folder with a ``vc.toml``, validated once on load.

Every problem is a :class:`ConfigError` naming the file and the field. Vehicles, routes and
vTypes are read from the SUMO files themselves (sumocfg -> route and additional files), so
convoy membership is checked before SUMO starts.
"""

from __future__ import annotations

import math
import re
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from .channel import DelayEpisode
from .controller import ControllerParams
from .errors import ConfigError
from .train import TrainParams, check_follower_pair

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

CONFIG_NAME = "vc.toml"
RAIL_CLASSES = frozenset(
    {"rail", "rail_urban", "rail_electric", "rail_fast", "subway", "tram", "cable_car"}
)
_TOP_KEYS = {
    "sumocfg",
    "step_length_s",
    "end_s",
    "trajectory_every_s",
    "station_policy",
    "controller",
    "train",
    "trains",
    "convoys",
    "t2t",
}
STATION_POLICIES = ("convoy", "sequential")


@dataclass(frozen=True)
class VehicleInfo:
    """A vehicle as the SUMO route files declare it."""

    id: str
    vtype: str
    vclass: str
    route: tuple[str, ...]
    depart: float
    source: str


@dataclass(frozen=True)
class DelaySpec:
    """A T2T delay episode (9) on the link predecessor -> ``follower``."""

    follower: str
    start_s: float
    tau_s: float
    end_s: float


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

    def train_for(self, vtype: str) -> TrainParams:
        """The physics of a vType's trains: ``[trains.<vType>]``, else ``[train]``."""
        return self.trains.get(vtype, self.train)

    @property
    def predecessor(self) -> dict[str, str]:
        """follower id -> predecessor id."""
        return {c[i]: c[i - 1] for c in self.convoys for i in range(1, len(c))}

    @property
    def convoy_of(self) -> dict[str, str]:
        """train id -> convoy name (its leader's id)."""
        return {t: c[0] for c in self.convoys for t in c}


def _number(data: dict, key: str, source: str, default=None, positive=True, prefix=""):
    if key not in data:
        if default is None:
            raise ConfigError(f"{prefix}{key}", "missing", source)
        return default
    value = data[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f"{prefix}{key}", f"must be a finite number, got {value!r}", source)
    if positive and value <= 0:
        raise ConfigError(f"{prefix}{key}", f"must be > 0, got {value!r}", source)
    return float(value)


def _read_toml(path: Path) -> dict:
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise ConfigError("file", "not found", str(path)) from None
    except tomllib.TOMLDecodeError as err:
        raise ConfigError("syntax", f"invalid TOML ({err})", str(path)) from None


def _parse_xml(path: Path, field_name: str, source: str) -> ET.Element:
    if not path.is_file():
        raise ConfigError(field_name, f"file not found: {path}", source)
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as err:
        raise ConfigError("xml", f"malformed XML ({err})", str(path)) from None


def read_sumocfg(path: Path, source: str) -> dict[str, list[Path]]:
    """Input files of a .sumocfg: {'net-file': [...], 'route-files': [...], ...}."""
    root = _parse_xml(path, "sumocfg", source)
    files: dict[str, list[Path]] = {}
    for key in ("net-file", "route-files", "additional-files"):
        node = root.find(f".//{key}")
        values = node.get("value", "") if node is not None else ""
        files[key] = [path.parent / v.strip() for v in values.split(",") if v.strip()]
    if not files["net-file"]:
        raise ConfigError("net-file", "missing in the sumocfg", str(path))
    for key, paths in files.items():
        for p in paths:
            if not p.is_file():
                raise ConfigError(key, f"file not found: {p}", str(path))
    return files


def read_vehicles(files: dict[str, list[Path]]) -> dict[str, VehicleInfo]:
    """Vehicles (and flow vehicles ``flowid.N``) declared in the route/additional files."""
    vtypes: dict[str, str] = {"DEFAULT_VEHTYPE": "passenger", "DEFAULT_RAILTYPE": "rail"}
    routes: dict[str, tuple[str, ...]] = {}
    roots = [
        (p, _parse_xml(p, "route-files", str(p)))
        for p in files["additional-files"] + files["route-files"]
    ]
    for _, root in roots:
        for vt in root.iter("vType"):
            vtypes[vt.get("id")] = vt.get("vClass", "passenger")
        for r in root.iter("route"):
            if r.get("id"):
                routes[r.get("id")] = tuple(r.get("edges", "").split())
    vehicles: dict[str, VehicleInfo] = {}
    for path, root in roots:
        for tag in ("vehicle", "flow"):
            for v in root.iter(tag):
                vid = v.get("id")
                child = v.find("route")
                if child is not None:
                    edges = tuple(child.get("edges", "").split())
                else:
                    edges = routes.get(v.get("route", ""), tuple(v.get("edges", "").split()))
                vtype = v.get("type", "DEFAULT_VEHTYPE")
                vclass = vtypes.get(vtype, "passenger")
                try:
                    depart = float(v.get("depart", v.get("begin", "0")))
                except ValueError:
                    depart = 0.0
                if tag == "vehicle":
                    vehicles[vid] = VehicleInfo(vid, vtype, vclass, edges, depart, str(path))
                else:
                    n = int(float(v.get("number", "0")))
                    for k in range(n):
                        fid = f"{vid}.{k}"
                        vehicles[fid] = VehicleInfo(fid, vtype, vclass, edges, depart, str(path))
    return vehicles


def _convoys(data: dict, vehicles: dict[str, VehicleInfo], source: str) -> list[tuple[str, ...]]:
    explicit = data.get("explicit")
    pattern = data.get("id_pattern")
    if explicit is None and pattern is None:
        raise ConfigError("convoys", "give 'explicit' (lists of train ids) or 'id_pattern'", source)
    convoys: list[tuple[str, ...]] = []
    if explicit is not None:
        if not isinstance(explicit, list):
            raise ConfigError("convoys.explicit", "must be a list of lists of train ids", source)
        for i, c in enumerate(explicit):
            if not (isinstance(c, list) and all(isinstance(t, str) for t in c)):
                raise ConfigError(f"convoys.explicit[{i}]", "must be a list of train ids", source)
            for j, t in enumerate(c):
                if t not in vehicles:
                    raise ConfigError(
                        f"convoys.explicit[{i}][{j}]",
                        f"unknown train id {t!r} (not in the route files)",
                        source,
                    )
            convoys.append(tuple(c))
    if pattern is not None:
        try:
            rx = re.compile(pattern)
        except (re.error, TypeError) as err:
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
        groups: dict[str, list[tuple[int, str]]] = {}
        for vid, info in vehicles.items():
            m = rx.fullmatch(vid)
            if not m or (vtypes is not None and info.vtype not in vtypes):
                continue
            try:
                position = int(m.group("position"))
            except ValueError:
                raise ConfigError(
                    "convoys.id_pattern", f"position of {vid!r} is not an integer", source
                ) from None
            groups.setdefault(m.group("convoy"), []).append((position, vid))
        if not groups:
            raise ConfigError("convoys.id_pattern", f"matches no vehicle id ({pattern!r})", source)
        for name in sorted(groups, key=lambda g: min(vehicles[v].depart for _, v in groups[g])):
            convoys.append(tuple(v for _, v in sorted(groups[name])))
    seen: dict[str, int] = {}
    for i, c in enumerate(convoys):
        if len(c) < 2:
            raise ConfigError(
                f"convoys[{i}]", f"a convoy needs at least 2 trains, got {list(c)}", source
            )
        for j, t in enumerate(c):
            if t in seen:
                raise ConfigError(f"convoys[{i}][{j}]", f"train {t!r} is in two convoys", source)
            seen[t] = i
            info = vehicles[t]
            if info.vclass not in RAIL_CLASSES:
                raise ConfigError(
                    f"convoys[{i}][{j}]",
                    f"{t!r} is not a rail vehicle (vClass {info.vclass!r} of vType "
                    f"{info.vtype!r}; rail classes: {sorted(RAIL_CLASSES)})",
                    source,
                )
            if j > 0 and info.route != vehicles[c[j - 1]].route:
                raise ConfigError(
                    f"convoys[{i}][{j}]",
                    f"follower {t!r} is on another route than its predecessor {c[j - 1]!r}",
                    source,
                )
    return convoys


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate a scenario folder (or its vc.toml)."""
    path = Path(path)
    if path.is_dir():
        config_file = path / CONFIG_NAME
    else:
        config_file = path
    if not config_file.exists():
        if not path.exists():
            raise ConfigError("scenario", f"no such folder or file: {path}")
        raise ConfigError("file", f"no {CONFIG_NAME} here (the VC configuration)", str(config_file))
    src = str(config_file)
    data = _read_toml(config_file)
    for key in data:
        if key not in _TOP_KEYS:
            raise ConfigError(key, f"unknown key (known: {sorted(_TOP_KEYS)})", src)
    folder = config_file.parent

    if "sumocfg" in data:
        if not isinstance(data["sumocfg"], str):
            raise ConfigError("sumocfg", "must be a file name", src)
        sumocfg = folder / data["sumocfg"]
        if not sumocfg.is_file():
            raise ConfigError("sumocfg", f"file not found: {sumocfg}", src)
    else:
        found = sorted(folder.glob("*.sumocfg"))
        if len(found) != 1:
            raise ConfigError(
                "sumocfg", f"give it: found {len(found)} .sumocfg files in {folder}", src
            )
        sumocfg = found[0]
    files = read_sumocfg(sumocfg, src)
    vehicles = read_vehicles(files)

    step = _number(data, "step_length_s", src, default=0.1)
    end = _number(data, "end_s", src, default=-1.0, positive=False)
    if end != -1.0 and end <= 0:
        raise ConfigError("end_s", f"must be > 0, got {end}", src)
    every = _number(data, "trajectory_every_s", src, default=1.0)
    if every < step - 1e-12:
        raise ConfigError("trajectory_every_s", f"must be >= step_length_s = {step}", src)

    policy = data.get("station_policy", "convoy")
    if policy not in STATION_POLICIES:
        raise ConfigError(
            "station_policy", f"must be one of {STATION_POLICIES}, got {policy!r}", src
        )
    for table in ("controller", "train", "convoys", "t2t"):
        if table in data and not isinstance(data[table], dict):
            raise ConfigError(table, "must be a table", src)
    controller = ControllerParams.from_mapping(data.get("controller", {}), src, "controller.")
    train = TrainParams.from_mapping(data.get("train", {}), src, "train.")
    check_follower_pair(train, train, "train.")
    per_vtype = data.get("trains", {})
    if not isinstance(per_vtype, dict):
        raise ConfigError("trains", "must be a table of [trains.<vType>] tables", src)
    trains = {}
    for vtype, table in per_vtype.items():
        if not isinstance(table, dict):
            raise ConfigError(f"trains.{vtype}", "must be a table of train parameters", src)
        trains[vtype] = TrainParams.from_mapping(
            {**data.get("train", {}), **table}, src, f"trains.{vtype}."
        )
    if "convoys" not in data:
        raise ConfigError("convoys", "missing: which trains form which convoy", src)
    convoys = _convoys(data["convoys"], vehicles, src)
    for i, c in enumerate(convoys):
        for j in range(1, len(c)):
            check = [trains.get(vehicles[t].vtype, train) for t in (c[j], c[j - 1])]
            try:
                check_follower_pair(check[0], check[1])
            except ConfigError as err:
                raise ConfigError(f"convoys[{i}][{j}]", f"{c[j]!r}: {err.problem}", src) from None

    delays = []
    followers = {c[i] for c in convoys for i in range(1, len(c))}
    t2t = data.get("t2t", {})
    for i, d in enumerate(t2t.get("delays", [])):
        prefix = f"t2t.delays[{i}]."
        if not isinstance(d, dict):
            raise ConfigError(f"t2t.delays[{i}]", "must be a table", src)
        follower = d.get("follower")
        if follower not in followers:
            raise ConfigError(
                f"{prefix}follower", f"{follower!r} is not a follower of any convoy", src
            )
        spec = DelaySpec(
            follower,
            *(
                _number(d, k, src, positive=False, prefix=prefix)
                for k in ("start_s", "tau_s", "end_s")
            ),
        )
        try:
            DelayEpisode(0, spec.start_s, spec.tau_s, spec.end_s)
        except ConfigError as err:
            raise ConfigError(f"{prefix}{err.field}", err.problem, src) from None
        delays.append(spec)

    return Scenario(
        folder,
        config_file,
        sumocfg,
        step,
        None if end == -1.0 else end,
        every,
        controller,
        train,
        tuple(convoys),
        tuple(delays),
        vehicles,
        policy,
        trains,
    )
