#!/usr/bin/env bash
# Soak: mimicd on 127.0.0.1 under mixed load for a long while (default 10 minutes): 64 keep-alive
# connections asking for trajectories (4 s at 100 Hz, JSON, random start/goal pairs), with an
# upload of a CSV demo (extraction job included) every UPLOAD_EVERY requests. Reports errors
# (target 0), latency percentiles, the server's RSS every 30 s (target: flat) and the demos and
# jobs it went through. Bounded: stops by itself.
# Usage: bench/soak.sh [BUILD_DIR] [SECONDS] [CONNECTIONS]
set -euo pipefail
build=${1:-build/release}
seconds=${2:-600}
connections=${3:-64}
work=$(mktemp -d)
"$build/server/mimicd" --port 0 --data-dir "$work/data" --port-file "$work/port" --threads "${MIMIC_THREADS:-2}" >"$work/log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do [[ -s $work/port ]] && break; sleep 0.1; done
url="http://127.0.0.1:$(cat "$work/port")"
curl -sf -XPOST "$url/v1/libraries" -H 'Content-Type: application/json' -d '{"name":"bench"}' >/dev/null
"$build/client/mimic" upload examples/pick-and-place.csv --learn bench/pick --wait --server "$url" >/dev/null
/usr/bin/python3 - "$work/targets" <<'PY'
import random, sys
random.seed(1)
with open(sys.argv[1], "w") as f:
    for _ in range(512):
        s = [random.uniform(0.35, 0.55), random.uniform(-0.35, -0.25), random.uniform(0.2, 0.3)]
        g = [random.uniform(0.45, 0.55), random.uniform(0.1, 0.3), random.uniform(0.28, 0.34)]
        fmt = lambda p: ",".join(f"{v:.4f}" for v in p)
        f.write(f"/v1/libraries/bench/skills/pick/trajectory?start={fmt(s)}&goal={fmt(g)}&duration=4&dt=0.01&continue_past_tau=false\n")
PY
rss() { grep VmRSS /proc/$pid/status | awk '{print $2}'; }
echo "soak: $connections connections for $seconds s, an upload every ${UPLOAD_EVERY:-1000} requests; RSS at start $(rss) kB"
(
  for ((t = 30; t <= seconds; t += 30)); do
    sleep 30
    kill -0 $pid 2>/dev/null || exit 0
    echo "  t=${t}s RSS $(rss) kB"
  done
) &
sampler=$!
TARGETS="$work/targets" UPLOAD=examples/pick-and-place.csv UPLOAD_EVERY="${UPLOAD_EVERY:-1000}" \
  wrk -t"${WRK_THREADS:-2}" -c"$connections" -d"${seconds}s" --timeout 10s -s bench/soak.lua "$url" | grep -E 'Requests/sec|wrk:|Non-2xx'
kill $sampler 2>/dev/null || true
wait $sampler 2>/dev/null || true
jobs=$(curl -sf "$url/metrics" | grep '^mimic_jobs{' | tr '\n' ' ')
echo "after: RSS $(rss) kB (peak $(grep VmHWM /proc/$pid/status | awk '{print $2}') kB); $jobs"
echo "demos stored: $(curl -sf "$url/v1/demos?limit=1000" | /usr/bin/python3 -c 'import json,sys; print(len(json.load(sys.stdin)["demos"]), "(first page)")')"
