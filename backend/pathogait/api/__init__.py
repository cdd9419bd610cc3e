"""The REST API and the dashboard's server (FastAPI): the only part of pathogait that knows HTTP and pydantic.

``app.create_app`` builds the application; ``server.run`` serves it with uvicorn. Simulations run in a pool
of worker processes (``pool``), their results are cached (``cache``), settings come from ``PATHOGAIT_*``
environment variables (``settings``).
"""
