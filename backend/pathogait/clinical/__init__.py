"""Clinical gait analysis: cycles normalised to 0–100 % (:mod:`.cycle`), Rancho phases (:mod:`.phases`), effort,
spatiotemporal parameters, scores against human norms (:mod:`.scores`, :mod:`.norms`), the pathologies and their
presets, and the stick figure."""
