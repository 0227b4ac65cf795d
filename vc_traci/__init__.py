"""vc_traci: virtually coupled trains under a HOCBF safety controller, as a SUMO plugin.

The math (train model, spacing, reference, barriers, QP, T2T channel, controller) is pure numpy
and imports no SUMO; :mod:`vc_traci.sumo` is the only package that talks to libsumo/traci.
"""

__version__ = "0.1.0"
