"""Reproduction of Ephanov & Hurmuzlu (2001): its claims (:mod:`.claims`), figures (:mod:`.figures`) and the
report that evaluates them (:mod:`.reproduce`)."""
