"""Errors raised by vc_traci.

Library code raises these; only the CLI turns them into one line on stderr and exit code 2.
"""

from __future__ import annotations


class VcTraciError(Exception):
    """Base class for every error vc_traci raises on purpose."""


class ConfigError(VcTraciError, ValueError):
    """An invalid parameter or input file.

    The message names where the value came from (``source``, usually a file path), the field and
    what is wrong with it, so that one line tells the user what to fix.
    """

    def __init__(self, field: str, problem: str, source: str | None = None):
        self.field = field
        self.problem = problem
        self.source = source
        where = f"{source}: " if source else ""
        super().__init__(f"{where}{field}: {problem}")
