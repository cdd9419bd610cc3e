# pathogait: the dashboard and REST API for a teaching lab.
#   docker build -t pathogait .
#   docker run --rm -p 8000:8000 pathogait          # then open http://localhost:8000/
# The first stage builds the wheel (the reference data and the dashboard are inside it); the image holds only
# a virtual environment with that wheel and its dependencies, without pip, setuptools or the test suites that
# numpy, scipy, pandas, numba and llvmlite ship.
FROM python:3.11-slim AS wheel
ENV PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1
WORKDIR /src
COPY pyproject.toml setup.py README.md ./
COPY backend ./backend
COPY data ./data
COPY frontend ./frontend
RUN python3 -m pip wheel --no-deps -w /dist .

FROM python:3.11-slim
ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PATH=/opt/venv/bin:$PATH \
    NUMBA_CACHE_DIR=/var/cache/pathogait/numba
COPY --from=wheel /dist /dist
RUN python3 -m venv /opt/venv \
    && PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1 /opt/venv/bin/pip install -q /dist/*.whl \
    && /opt/venv/bin/pip uninstall -q -y pip setuptools \
    && rm -rf /dist \
    && find /opt/venv/lib -depth -type d -name tests -path "*-packages/*" -exec rm -rf {} + \
    && python3 -m compileall -q /opt/venv/lib \
    && useradd --system --uid 10001 --home-dir /nonexistent --shell /usr/sbin/nologin pathogait \
    && mkdir -p "$NUMBA_CACHE_DIR" && chown pathogait "$NUMBA_CACHE_DIR"
USER pathogait
WORKDIR /tmp
# Build the compiled simulation kernels into NUMBA_CACHE_DIR as the user that runs the server, so that the
# server's start-up warm-up only loads them (unless the host's CPU differs from the builder's).
RUN pathogait simulate --steps 1 > /dev/null

EXPOSE 8000
HEALTHCHECK --interval=15s --timeout=5s --start-period=30s --retries=3 \
    CMD ["python", "-c", "import os, urllib.request; urllib.request.urlopen('http://127.0.0.1:%s/api/health' % os.environ.get('PATHOGAIT_PORT', '8000'), timeout=4)"]
CMD ["pathogait", "serve", "--host", "0.0.0.0"]
