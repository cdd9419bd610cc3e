#!/usr/bin/env bash
# Build the image, run it, wait for its health check, post one simulation, check the answer, remove it.
#   scripts/docker-smoke.sh [image-tag]        (uses $DOCKER_HOST if set; the container uses --network host)
# PATHOGAIT_SMOKE_PORT (default 18000) is the loopback port the container binds for the test.
set -euo pipefail
cd "$(dirname "$0")/.."
tag=${1:-pathogait:smoke}
port=${PATHOGAIT_SMOKE_PORT:-18000}
name=pathogait-smoke-$$
url=http://127.0.0.1:$port

echo "== build $tag"
docker build --network host -t "$tag" . | tail -n 3
cleanup() {
  status=$?
  if [ "$status" -ne 0 ]; then echo "== FAILED (exit $status); container log:"; docker logs "$name" 2>&1 | tail -40; fi
  docker rm -f "$name" >/dev/null 2>&1 || true
}
trap cleanup EXIT
echo "== run $name on $url"
docker run -d --network host --name "$name" -e PATHOGAIT_HOST=127.0.0.1 -e PATHOGAIT_PORT="$port" \
  --entrypoint pathogait "$tag" serve >/dev/null
echo "== user: $(docker exec "$name" id -un), data: $(docker exec "$name" python -c 'from pathogait.resources import shipped_folder; print(shipped_folder("data"))')"
for i in $(seq 90); do
  state=$(docker inspect -f '{{.State.Health.Status}}' "$name" 2>/dev/null || echo none)
  [ "$state" = healthy ] && break
  [ "$(docker inspect -f '{{.State.Running}}' "$name")" = true ] || { docker logs "$name"; exit 1; }
  sleep 2
done
echo "== health check: $state"
[ "$state" = healthy ] || { docker logs "$name" | tail -20; exit 1; }
python3 - "$url" <<'PY'
import json, sys, urllib.request
url = sys.argv[1]
health = json.load(urllib.request.urlopen(url + "/api/health", timeout=10))
print("GET /api/health ->", health["status"], health["version"], f"{health['workers']} workers")
body = json.dumps({"pathology": {"preset": "myelodysplasia", "severity": 50}, "max_steps": 3}).encode()
request = urllib.request.Request(url + "/api/simulate?detail=full", body, {"Content-Type": "application/json"})
with urllib.request.urlopen(request, timeout=600) as r:
    out, cache = json.load(r), r.headers["X-Pathogait-Cache"]
print("POST /api/simulate (myelodysplasia 50 %, 3 steps) ->", out["status"], "-", out["message"], f"(cache {cache})")
assert out["input"]["preset"] == "myelodysplasia" and out["input"]["severity_pct"] == 50
assert out["status"] in ("walking-converged", "walking-not-converged", "fell", "failed"), out["status"]
assert out["reference_curves"]["id"] == "fukuchi2018-adults", "reference data not found in the image"
if out["cycle"]:
    print("  cycle: 101 samples, sagittal GPS %.1f deg" % out["comparison"]["reference"]["sagittal_gps"])
page = urllib.request.urlopen(url + "/", timeout=10).read().decode()
print("GET / ->", "the dashboard" if "not installed" not in page else "the 'dashboard not installed' page")
PY
echo "== smoke test passed; removing $name"
