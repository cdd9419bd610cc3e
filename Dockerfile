# pathogait: the dashboard and REST API for a teaching lab.
#   docker build -t pathogait .
#   docker run --rm -p 8000:8000 pathogait          # then open http://localhost:8000/
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PATH=/opt/venv/bin:$PATH \
    PATHOGAIT_DATA_DIR=/app/data \
    PATHOGAIT_FRONTEND_DIR=/app/frontend \
    NUMBA_CACHE_DIR=/var/cache/pathogait/numba

WORKDIR /app
RUN python3 -m venv /opt/venv
COPY pyproject.toml README.md ./
COPY backend ./backend
RUN pip install . && rm -rf backend build
COPY data ./data
COPY frontend ./frontend
RUN python -m compileall -q /opt/venv/lib \
    && useradd --system --uid 10001 --home-dir /app --shell /usr/sbin/nologin pathogait \
    && mkdir -p "$NUMBA_CACHE_DIR" && chown pathogait "$NUMBA_CACHE_DIR"
USER pathogait
# Warm what can be cached (compiled simulation kernels, in NUMBA_CACHE_DIR) as the user that runs the server,
# so that nothing is fetched or compiled at run time.
RUN pathogait simulate --steps 1 > /dev/null

EXPOSE 8000
HEALTHCHECK --interval=15s --timeout=5s --start-period=30s --retries=3 \
    CMD ["python", "-c", "import os, urllib.request; urllib.request.urlopen('http://127.0.0.1:%s/api/health' % os.environ.get('PATHOGAIT_PORT', '8000'), timeout=4)"]
CMD ["pathogait", "serve", "--host", "0.0.0.0"]
