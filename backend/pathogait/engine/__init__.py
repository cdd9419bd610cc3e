"""The walk: step loop, impacts and results (:mod:`.walk`), and the two step integrators, scipy's
(:mod:`.scipy_step`, readable) and the compiled one (:mod:`.compiled`, fast)."""
