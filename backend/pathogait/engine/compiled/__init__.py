"""The compiled step integrator: generated dynamics (:mod:`._generated`), the controller and forward dynamics on
scalars (:mod:`.kernel`), Dormand–Prince with events and dense output (:mod:`.ode`), and the step (:mod:`.step`)."""
