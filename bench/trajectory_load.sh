#!/usr/bin/env bash
# Trajectory serving under load: mimicd on 127.0.0.1 with the example skill, 64 keep-alive
# connections asking for 4 s trajectories at 100 Hz (JSON) for random start/goal pairs.
# Target: >= 5,000 requests/s on 2 cores, p99 <= 10 ms. Bounded: stops by itself.
# Usage: bench/trajectory_load.sh [BUILD_DIR] [SECONDS] [CONNECTIONS]
# By default wrk asks as fast as it is answered (the throughput; its latency is then queueing at
# saturation). RATE=5000 paces the same connections at 5,000 requests/s with bench/http_load
# (an open loop, latency from each request's due time): the p99 at that load.
set -euo pipefail
build=${1:-build/release}
seconds=${2:-10}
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
