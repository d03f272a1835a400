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
source "$(dirname "$0")/bench_server.sh"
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
