"""The five-link biped: parameters and kinematics (:mod:`.model`), equations of motion (:mod:`.dynamics`,
generated into :mod:`._generated_dynamics`) and the plastic impact (:mod:`.impact`)."""
