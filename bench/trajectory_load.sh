#!/usr/bin/env bash
# Trajectory serving under load: mimicd on 127.0.0.1 with the example skill, 64 keep-alive
# connections asking for 4 s trajectories at 100 Hz (JSON) for random start/goal pairs.
# Target: >= 5,000 requests/s on 2 cores, p99 <= 10 ms. Bounded: stops by itself.
# OBSTACLES=5 names five obstacles in every request (docs/obstacles.md; target >= 2,000 requests/s).
# SPREAD=1 asks every request for its spread, VIA=1 for a via-point, of bench/pick learned from five
# variations (DEMOS=5 alone: the same version's plain trajectories); MIMIC_DISTRIBUTION_MEMO=0 has
# the server read and parse the distribution for every request (docs/performance.md#spread-and-via).
# Usage: bench/trajectory_load.sh [BUILD_DIR] [SECONDS] [CONNECTIONS]
# By default wrk asks as fast as it is answered (the throughput; its latency is then queueing at
# saturation). RATE=5000 paces the same connections at 5,000 requests/s with bench/http_load
# (an open loop, latency from each request's due time): the p99 at that load.
set -euo pipefail
build=${1:-build/release}
seconds=${2:-10}
connections=${3:-64}
source "$(dirname "$0")/bench_server.sh"
body=$(curl -sf "$url$(head -1 "$work/targets")" | wc -c)
echo "one response: $body bytes (401 samples); server threads ${MIMIC_THREADS:-2}; $connections connections for $seconds s"
ticks() { awk '{print $14 + $15}' /proc/$pid/stat; }
before=$(ticks)
if [[ -n ${RATE:-} ]]; then
  "$build/bench/http_load" --port "$(cat "$work/port")" --connections "$connections" --seconds "$seconds" \
    --threads "${LOAD_THREADS:-1}" --rate "$RATE" "$work/targets"
elif command -v wrk >/dev/null && [[ ${LOAD_TOOL:-wrk} == wrk ]]; then
  # wrk (Debian's), the lean generator: it leaves most of the two cores to the server.
  TARGETS="$work/targets" wrk -t"${WRK_THREADS:-2}" -c"$connections" -d"${seconds}s" -s bench/targets.lua "$url" | grep -E 'Requests/sec|Transfer|wrk:'
else
  "$build/bench/http_load" --port "$(cat "$work/port")" --connections "$connections" --seconds "$seconds" --threads "${LOAD_THREADS:-2}" "$work/targets"
fi
after=$(ticks)
echo "server CPU: $(( (after - before) * 100 / $(getconf CLK_TCK) / seconds ))% of one core (the load generator shares the same 2 cores)"
echo "server peak RSS: $(grep VmHWM /proc/$pid/status | awk '{print $2, $3}')"
