"""vc_traci: virtually coupled trains under a HOCBF safety controller, as a SUMO plugin.

Layers, top to bottom (imports only run downward; ``tests/test_layers.py`` checks it):

- :mod:`vc_traci.cli` -- command line: parses arguments, calls library functions;
- :mod:`vc_traci.studies` -- the paper's case study, capacity, sweeps, safety table, benchmarks;
- :mod:`vc_traci.sumo` -- the SUMO adapter, the only code that talks to libsumo/traci/sumolib;
  :mod:`vc_traci.standalone` -- the SUMO-free simulator running the same follower step;
- :mod:`vc_traci.config` -- a scenario folder's ``vc.toml`` and SUMO files, validated once;
- :mod:`vc_traci.control` -- the control math, pure numpy (train, spacing, channel, reference,
  barriers, QP, controller, follower step).

The public API: ``load_scenario``, ``run_scenario``, ``VirtualCouplingListener`` and
``read_table`` (imported on first use, so ``import vc_traci`` loads no SUMO).
"""

from ._version import __version__

__all__ = ["VirtualCouplingListener", "load_scenario", "read_table", "run_scenario", "__version__"]


def __getattr__(name: str):
    if name == "load_scenario":
        from .config import load_scenario

        return load_scenario
    if name == "run_scenario":
        from .sumo.runner import run_scenario

        return run_scenario
    if name == "read_table":
        from .outputs import read_table

        return read_table
    if name == "VirtualCouplingListener":
        from .sumo.plugin import VirtualCouplingListener

        return VirtualCouplingListener
    raise AttributeError(f"module 'vc_traci' has no attribute {name!r}")
