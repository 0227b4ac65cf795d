"""Strict checks of values read from TOML files, shared by every loader (vc.toml, sweep specs).

Each helper raises :class:`ConfigError` naming the source file and the field; none converts a
value silently. TOML allows ``nan``, ``inf`` and integers of any size, so numbers are checked for
being finite and bounded before anything computes with them.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from .errors import ConfigError

MAX_ABS = 1e12  # no configuration number is legitimately larger; bigger ints would overflow float
MAX_TIME_S = 1e9  # times (start_s, end_s, ...) are within this many seconds
MAX_STEPS = 10_000_000  # a run of more steps than this is refused


def type_name(value) -> str:
    """A user's word for a TOML value's type."""
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, int):
        return "an integer"
    if isinstance(value, float):
        return "a float"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return "an array"
    if isinstance(value, dict):
        return "a table"
    return type(value).__name__


def describe(value) -> str:
    text = repr(value)
    if len(text) > 60:
        text = text[:57] + "..."
    return f"{text} ({type_name(value)})"


def check_keys(
    table: dict, known: Iterable[str], prefix: str, source: str | None, what: str = "key"
) -> None:
    """Reject any key of ``table`` not in ``known``, naming it and listing the known ones."""
    known = sorted(known)
    for key in table:
        if key not in known:
            raise ConfigError(f"{prefix}{key}", f"unknown {what} (known: {known})", source)


def table(value, field: str, source: str | None, what: str = "a table") -> dict:
    if not isinstance(value, dict):
        raise ConfigError(field, f"must be {what}, got {describe(value)}", source)
    return value


def number(
    value,
    field: str,
    source: str | None,
    *,
    lo: float | None = None,
    hi: float | None = None,
    lo_open: bool = False,
    integer: bool = False,
) -> float:
    """A finite number (an integer if ``integer``) in [lo, hi] ((lo, hi] if ``lo_open``)."""
    kind = "an integer" if integer else "a finite number"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(field, f"must be {kind}, got {describe(value)}", source)
    if integer and not isinstance(value, int):
        raise ConfigError(field, f"must be {kind}, got {describe(value)}", source)
    if isinstance(value, int) and abs(value) > MAX_ABS:
        raise ConfigError(field, f"must be at most {MAX_ABS:g} in magnitude, got {value}", source)
    if not math.isfinite(value):
        raise ConfigError(field, f"must be {kind}, got {value:g}", source)
    if abs(value) > MAX_ABS:
        raise ConfigError(field, f"must be at most {MAX_ABS:g} in magnitude, got {value}", source)
    if lo is not None and (value <= lo if lo_open else value < lo):
        raise ConfigError(
            field, f"must be {'>' if lo_open else '>='} {lo:g}, got {value:g}", source
        )
    if hi is not None and value > hi:
        raise ConfigError(field, f"must be <= {hi:g}, got {value:g}", source)
    return int(value) if integer else float(value)


def string(value, field: str, source: str | None, choices: Iterable[str] | None = None) -> str:
    if not isinstance(value, str):
        raise ConfigError(field, f"must be a string, got {describe(value)}", source)
    if not value.strip():
        raise ConfigError(field, "must not be empty", source)
    if choices is not None and value not in tuple(choices):
        raise ConfigError(field, f"must be one of {tuple(choices)}, got {value!r}", source)
    return value


def string_list(value, field: str, source: str | None) -> list[str]:
    """A non-empty array of non-empty strings."""
    if not isinstance(value, list):
        raise ConfigError(field, f"must be an array of strings, got {describe(value)}", source)
    if not value:
        raise ConfigError(field, "must not be empty", source)
    for i, item in enumerate(value):
        string(item, f"{field}[{i}]", source)
    return list(value)
