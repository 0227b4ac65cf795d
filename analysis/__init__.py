"""Metrics and figures over vc_traci run outputs (run folders in, tables and figures out)."""
