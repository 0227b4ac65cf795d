"""Studies built on the simulators: the paper's case study, capacity comparison, parameter
sweeps, the safety table and fault scenarios, and the benchmarks. Each SUMO run of a study
runs in its own interpreter (:mod:`vc_traci.studies.isolation`)."""
