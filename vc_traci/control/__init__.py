"""The control math (pure numpy, no SUMO): train model (1)-(3), spacing (4)-(7), T2T channel (9),
reference (11)-(13), barriers (15)-(21) and the discrete-time formulation, QP (22), one batched
control step and one follower step (channel + control + Euler integration).

Nothing here imports libsumo, traci or sumolib (``tests/test_layers.py`` checks it).
"""
