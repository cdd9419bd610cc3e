"""Analyses: one request simulated, normalised and compared (:mod:`.analyse`), the normal-gait baseline
(:mod:`.normal`), severity sweeps (:mod:`.sweep`) and the JSON shaping of results (:mod:`.serialise`)."""
