"""pathogait: pathological gait from a five-link biped walking simulator.

The physics core (model, dynamics, impact, control, simulate, gait cycle, comparison) never imports the web
layer; only :mod:`pathogait.api` knows FastAPI and pydantic.
"""

__version__ = "0.1.0"
