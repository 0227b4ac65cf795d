"""The vc.toml schema: every key of every table, as data.

The single source of (a) the keys the loader (:mod:`vc_traci.config`) accepts in each table and
(b) the reference in docs/configuration.md (``python -m vc_traci config-reference`` prints it;
``tests/test_config_reference.py`` checks that the docs' copy is the generated text, that
every field of :class:`ControllerParams` and :class:`TrainParams` has an entry, and that every
default here is the code's).
"""

from __future__ import annotations

from dataclasses import dataclass

from .control.barriers import CLASS_K_KINDS
from .control.controller import FORMULATIONS, INFEASIBLE_BRAKING
from .control.controller import PLAUSIBLE as CONTROLLER_RANGES
from .control.qp import BACKENDS
from .control.train import PLAUSIBLE as TRAIN_RANGES
from .outputs import OUTPUT_FORMATS

STATION_POLICIES = ("convoy", "sequential")


class _Required:
    def __repr__(self) -> str:
        return "REQUIRED"


REQUIRED = _Required()  # no default: the key must be given
COMPUTED = object()  # the default is not a constant: ``default_text`` says what it is


@dataclass(frozen=True)
class Key:
    """One key of a vc.toml table.

    ``table``: "" (top level), "controller", "train" (also every ``[trains.<vType>]``),
    "convoys", "t2t" or "t2t.delays" (each ``[[t2t.delays]]`` entry). ``type``: the TOML type
    in words; ``unit``: the SI unit of a number ("1" if dimensionless), else what the string
    names; ``limits``: the allowed values or range; ``choices``: a string's allowed values.
    """

    table: str
    name: str
    type: str
    unit: str
    default: object
    doc: str
    limits: str = ""
    choices: tuple[str, ...] = ()
    default_text: str = ""

    @property
    def path(self) -> str:
        """The key as a user writes it: ``controller.d0_m``, ``t2t.delays[i].tau_s``."""
        prefix = {"": "", "t2t.delays": "t2t.delays[i]."}.get(self.table, f"{self.table}.")
        return prefix + self.name


def _range(ranges: dict, name: str, extra: str = "") -> str:
    """The plausible range the code enforces, as text (``lo to hi``), plus ``extra``."""
    lo, hi = ranges[name]
    return f"{_short(lo)} to {_short(hi)}" + (f", {extra}" if extra else "")


def _short(x: float) -> str:
    """1e8, not 1e+08."""
    return f"{x:g}".replace("e+0", "e").replace("e-0", "e-").replace("e+", "e")


_NUM = "number"
_STR = "string"
_TABLE = "table"

KEYS: tuple[Key, ...] = (
    # top level
    Key(
        "",
        "sumocfg",
        _STR,
        "file",
        COMPUTED,
        "SUMO configuration, relative to vc.toml; must be a file",
        default_text="the only `*.sumocfg` in the folder",
    ),
    Key(
        "",
        "step_length_s",
        _NUM,
        "s",
        0.1,
        "SUMO step = control period",
        "0.001 to 5, a multiple of 0.001 (SUMO rounds to ms)",
    ),
    Key(
        "",
        "end_s",
        _NUM,
        "s",
        COMPUTED,
        "end of the run",
        "> 0, <= 1e9; `end_s / step_length_s` <= 1e7 steps (also checked on the sumocfg's end)",
        default_text="the sumocfg's `end`",
    ),
    Key(
        "",
        "trajectory_every_s",
        _NUM,
        "s",
        1.0,
        "sampling of the trajectory table (not written: `step_length_s` where that is longer)",
        ">= `step_length_s`, <= 1e9",
    ),
    Key(
        "",
        "deadlock_after_s",
        _NUM,
        "s",
        600.0,
        "the run stops as a deadlock when no train on the network has moved more than 0.1 m "
        "for this long (`run --deadlock-after`)",
        "> 0, <= 1e9",
    ),
    Key(
        "",
        "regen_efficiency",
        _NUM,
        "1",
        0.0,
        "share of the braking work at the wheel that regenerative braking recovers, for "
        "summary.json's net energy (`energy.net_kwh`); 0: none",
        "0 to 1",
    ),
    Key(
        "",
        "station_policy",
        _STR,
        "",
        "convoy",
        "`convoy`: a convoy shares a platform; `sequential`: one train per platform",
        choices=STATION_POLICIES,
    ),
    Key(
        "",
        "output_format",
        _STR,
        "",
        "parquet",
        "format of `run`'s tables (trajectory, stations, headways, passes, couplings): "
        "`parquet` (`<table>.parquet`, full precision) or `csv` (`<table>.csv`, rounded) "
        "(`run --format`)",
        choices=OUTPUT_FORMATS,
    ),
    Key(
        "",
        "controller",
        _TABLE,
        "",
        COMPUTED,
        "controller parameters (below)",
        default_text="defaults",
    ),
    Key(
        "",
        "train",
        _TABLE,
        "",
        COMPUTED,
        "train physics of every vType without a `[trains.<vType>]`",
        default_text="Table I",
    ),
    Key(
        "",
        "trains",
        "table of tables",
        "",
        COMPUTED,
        "`[trains.<vType>]`: the keys of `[train]`, overriding it for that vType's trains; the "
        "vType must be used by a vehicle",
        default_text="none",
    ),
    Key(
        "",
        "convoys",
        _TABLE,
        "",
        COMPUTED,
        "which trains form which convoy (below)",
        default_text='required unless `coupling.mode = "dynamic"`',
    ),
    Key(
        "",
        "coupling",
        _TABLE,
        "",
        COMPUTED,
        "how convoys form: static (`[convoys]`) or dynamically as trains meet (below)",
        default_text="static",
    ),
    Key("", "t2t", _TABLE, "", COMPUTED, "the T2T link (below)", default_text="no delays"),
    # [controller]
    Key(
        "controller",
        "d0_m",
        _NUM,
        "m",
        10.0,
        "standstill margin d0",
        _range(CONTROLLER_RANGES, "d0_m"),
    ),
    Key(
        "controller",
        "eps_c_s",
        _NUM,
        "s",
        5.0,
        "convergence time eps_c",
        _range(CONTROLLER_RANGES, "eps_c_s"),
    ),
    Key("controller", "cost_weight", _NUM, "1", 1.0, "H in (22)", "> 0"),
    Key(
        "controller",
        "formulation",
        _STR,
        "",
        "paper",
        "`paper`: HOCBF (18)/(21); `discrete`: RBD kept at every step",
        choices=FORMULATIONS,
    ),
    Key(
        "controller",
        "class_k",
        _STR,
        "",
        "square",
        "alpha of (17)/(19): `square` k b^2 (paper), `signed_square` k b\\|b\\|, `linear` k b",
        choices=CLASS_K_KINDS,
    ),
    Key("controller", "class_k_gain", _NUM, "1", 1.0, "k of alpha", "> 0"),
    Key(
        "controller",
        "backend",
        _STR,
        "",
        "exact",
        "QP solver: `exact` (closed form) or `osqp`",
        choices=BACKENDS,
    ),
    Key(
        "controller",
        "infeasible_braking",
        _STR,
        "",
        "full",
        "what an infeasible follower applies: `full` -M B; `emergency` deceleration EB; "
        "`slack` the slack-relaxed QP",
        choices=INFEASIBLE_BRAKING,
    ),
    Key("controller", "slack_weight", _NUM, "1", 1e4, "rho / H of the slack-relaxed QP", "> 0"),
    Key(
        "controller",
        "tau_max_s",
        _NUM,
        "s",
        0.4,
        "discrete formulation: delays up to this use the nominal law",
        _range(CONTROLLER_RANGES, "tau_max_s"),
    ),
    # [train] and [trains.<vType>]
    Key("train", "mass_kg", _NUM, "kg", 383_000.0, "M", _range(TRAIN_RANGES, "mass_kg")),
    Key(
        "train",
        "length_m",
        _NUM,
        "m",
        100.0,
        "L; must equal the SUMO vType's `length` of every convoy member",
        _range(TRAIN_RANGES, "length_m"),
    ),
    Key(
        "train",
        "davis_c0",
        _NUM,
        "N/kg",
        0.01176,
        "C0 of the Davis resistance (2)",
        _range(TRAIN_RANGES, "davis_c0"),
    ),
    Key(
        "train",
        "davis_c1",
        _NUM,
        "N s/(m kg)",
        0.00077616,
        "C1 of (2)",
        _range(TRAIN_RANGES, "davis_c1"),
    ),
    Key(
        "train",
        "davis_c2",
        _NUM,
        "N s^2/(m^2 kg)",
        1.6e-5,
        "C2 of (2)",
        _range(TRAIN_RANGES, "davis_c2"),
    ),
    Key(
        "train",
        "service_brake",
        _NUM,
        "m/s^2",
        1.5,
        "SB: the braking a follower plans with",
        _range(TRAIN_RANGES, "service_brake", "<= EB and <= B; SB_i < EB_(i-1) in every convoy"),
    ),
    Key(
        "train",
        "emergency_brake",
        _NUM,
        "m/s^2",
        1.8,
        "EB: the most a train brakes; of a convoy leader, >= its vType's `emergencyDecel` and "
        "`decel`",
        _range(TRAIN_RANGES, "emergency_brake", ">= SB"),
    ),
    Key(
        "train",
        "max_brake",
        _NUM,
        "N/kg",
        2.0,
        "B of the force limits (3)",
        _range(TRAIN_RANGES, "max_brake", ">= SB"),
    ),
    Key(
        "train",
        "max_traction",
        _NUM,
        "N/kg",
        2.0,
        "T of the force limits (3)",
        _range(TRAIN_RANGES, "max_traction"),
    ),
    # [convoys]
    Key(
        "convoys",
        "explicit",
        "array of arrays of strings",
        "vehicle ids",
        COMPUTED,
        "each inner array is one convoy, leader first (one train alone: no followers)",
        default_text="none",
    ),
    Key(
        "convoys",
        "id_pattern",
        _STR,
        "regex",
        COMPUTED,
        "vehicle ids matched in full, with named groups `convoy` and `position` (an integer, "
        "0 = leader)",
        default_text="none",
    ),
    Key(
        "convoys",
        "vtypes",
        "array of strings",
        "vType ids",
        COMPUTED,
        "with `id_pattern` only: match only vehicles of these vTypes (each must be in use)",
        default_text="all",
    ),
    # [t2t]
    Key(
        "t2t",
        "delays",
        "array of tables",
        "",
        COMPUTED,
        "`[[t2t.delays]]` delay episodes (9), each with the four keys below",
        default_text="none",
    ),
    Key(
        "t2t.delays",
        "follower",
        _STR,
        "vehicle id",
        REQUIRED,
        "a follower of some convoy (the link is predecessor -> follower)",
    ),
    Key("t2t.delays", "start_s", _NUM, "s", REQUIRED, "t', start of the episode", "within +-1e9"),
    Key(
        "t2t.delays",
        "tau_s",
        _NUM,
        "s",
        REQUIRED,
        "tau, the delay (a large tau such as 1e7: link down for the rest of the run)",
        ">= 0",
    ),
    Key(
        "t2t.delays",
        "end_s",
        _NUM,
        "s",
        REQUIRED,
        "t'', end of the episode",
        "> start_s + tau_s, within +-1e9",
    ),
)

COUPLING_MODES = ("static", "dynamic")
TURNBACK_POLICIES = ("train", "convoy")
KEYS = KEYS + (
    # [coupling]
    Key(
        "coupling",
        "mode",
        _STR,
        "",
        "static",
        "`static`: the `[convoys]`; `dynamic`: a train couples to the train ahead when their "
        "paths coincide far enough and the RBD already holds, and is released before they "
        "diverge",
        choices=COUPLING_MODES,
    ),
    Key(
        "coupling",
        "min_common_m",
        _NUM,
        "m",
        1000.0,
        "dynamic: the paths must coincide at least this far ahead of the train ahead",
        "0 to 1e6",
    ),
    Key(
        "coupling",
        "range_m",
        _NUM,
        "m",
        500.0,
        "dynamic: T2T range, the farthest train ahead a train couples to",
        "1 to 1e5",
    ),
    Key(
        "coupling",
        "check_every_s",
        _NUM,
        "s",
        1.0,
        "dynamic: how often trains look for a train to couple to (not written: `step_length_s` "
        "where that is longer)",
        ">= `step_length_s`, <= 1e4",
    ),
    Key(
        "coupling",
        "turnback",
        _STR,
        "",
        "train",
        "where a predecessor reverses (a pocket, a platform turnback): `train`: its follower "
        "is released before the signal that protects the reversing track, each train turns "
        "back on its own under the line's signalling, and the convoy couples again after it "
        "(a static convoy closes up at the first platform after it, its leader holding there "
        "for its trains); "
        "`convoy` (static convoys): the whole convoy enters the pocket, which must hold it, "
        "stops, reverses, and leaves as one in reversed order (the last train in leads)",
        choices=TURNBACK_POLICIES,
    ),
)

TABLES = ("", "controller", "train", "convoys", "coupling", "t2t", "t2t.delays")
_TABLE_TITLES = {
    "": "top level",
    "controller": "`[controller]`",
    "train": "`[train]` and every `[trains.<vType>]`",
    "convoys": "`[convoys]`",
    "coupling": "`[coupling]`",
    "t2t": "`[t2t]`",
    "t2t.delays": "each `[[t2t.delays]]`",
}


def keys(table: str) -> tuple[Key, ...]:
    """The keys of one table, in the schema's order."""
    if table not in TABLES:
        raise KeyError(table)
    return tuple(k for k in KEYS if k.table == table)


def names(table: str) -> frozenset[str]:
    """The key names the loader accepts in ``table``."""
    return frozenset(k.name for k in keys(table))


def key(table: str, name: str) -> Key:
    for k in keys(table):
        if k.name == name:
            return k
    raise KeyError(f"{table}.{name}")


def default(table: str, name: str):
    """The constant default of a key (KeyError for a required or computed one)."""
    value = key(table, name).default
    if value is REQUIRED or value is COMPUTED:
        raise KeyError(f"{table}.{name} has no constant default")
    return value


def toml_value(value) -> str:
    """A value as vc.toml spells it."""
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, float):
        text = repr(value)
        return text if ("." in text or "e" in text or "n" in text) else text + ".0"
    return str(value)


def _default_cell(k: Key) -> str:
    if k.default is REQUIRED:
        return "required"
    if k.default is COMPUTED:
        return k.default_text
    return f"`{toml_value(k.default)}`"


def _limits_cell(k: Key) -> str:
    if k.choices:
        return "one of " + ", ".join(f"`{toml_value(c)}`" for c in k.choices)
    return k.limits


def reference_markdown() -> str:
    """The vc.toml reference table of docs/configuration.md (ends with a newline)."""
    lines = [
        "| key | type | unit | default | allowed | meaning |",
        "|---|---|---|---|---|---|",
    ]
    for table in TABLES:
        if table:
            lines.append(f"| **{_TABLE_TITLES[table]}** | | | | | |")
        for k in keys(table):
            cells = (f"`{k.path}`", k.type, k.unit, _default_cell(k), _limits_cell(k), k.doc)
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
