"""The SUMO adapter: the only package of vc_traci that imports libsumo, traci or sumolib.

- :mod:`.connection`: pick libsumo or traci (GUI) in one place and start SUMO.
- :mod:`.plugin`: :class:`VirtualCouplingListener`, a TraCI step listener that hands convoy
  followers to the HOCBF controller; usable in any libsumo/TraCI script.
- :mod:`.recorder`: trajectory samples and station events, each step, vectorised.
- :mod:`.runner`: the ``run`` command's loop and its output files.
"""
