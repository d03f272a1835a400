#!/usr/bin/env bash
# Trajectory reads from INSTANCES mimicd on one PostgreSQL (issue: scale-out), beside the same
# load on one mimicd on SQLite: the requests of bench/trajectory_load.sh (4 s at 100 Hz, random
# start/goal), the connections spread round-robin over the instances by bench/http_load.
# PostgreSQL is a throwaway cluster (tests/support/postgres.sh), stopped by its pid at exit.
# Usage: bench/scale_out.sh [BUILD_DIR] [SECONDS] [CONNECTIONS] [INSTANCES]
#   RATE=5000 paces the load (an open loop: latency from each request's due time, the p99 at that
#   load); without it, requests go as fast as they are answered (the throughput).
#   MIMIC_THREADS (default 2): I/O threads of each instance.
set -euo pipefail
build=${1:-build/release}
seconds=${2:-10}
connections=${3:-64}
instances=${4:-2}
source "$(dirname "$0")/postgres_bench.sh"

start_mimicd() {  # start_mimicd NAME ARGS...: its port in $work/NAME.port
  local name=$1
  shift
  "$build/server/mimicd" --port 0 --data-dir "$work/$name" --port-file "$work/$name.port" \
    --threads "${MIMIC_THREADS:-2}" "$@" >"$work/$name.log" 2>&1 &
  pids+=($!)
  for _ in $(seq 100); do [[ -s $work/$name.port ]] && return 0; sleep 0.1; done
  cat "$work/$name.log" >&2
  echo "scale_out: mimicd $name did not start" >&2
  exit 1
}

learn_on() {  # learn_on PORT: the example skill as bench/pick
  local url=http://127.0.0.1:$1
  curl -sf -XPOST "$url/v1/libraries" -H 'Content-Type: application/json' -d '{"name":"bench"}' >/dev/null
  "$build/client/mimic" upload "$root/examples/pick-and-place.csv" --learn bench/pick --wait --server "$url" >/dev/null
}

load() {  # load LABEL PORT...
  local label=$1 args=()
  shift
  for p in "$@"; do args+=(--port "$p"); done
  [[ -n ${RATE:-} ]] && args+=(--rate "$RATE")
  echo "--- $label: $connections connections for $seconds s${RATE:+ at $RATE req/s}"
  "$build/bench/http_load" "${args[@]}" --connections "$connections" --seconds "$seconds" \
    --threads "${LOAD_THREADS:-1}" "$work/targets" || true
}

/usr/bin/python3 "$root/bench/write_targets.py" "$work/targets"

start_mimicd sqlite
learn_on "$(cat "$work/sqlite.port")"
load "one instance, SQLite" "$(cat "$work/sqlite.port")"
kill "${pids[0]}"
wait "${pids[0]}" 2>/dev/null || true
pids=()

start_postgres
psql "$server" -q -c "CREATE DATABASE bench"
database=${server%/*}/bench
ports=()
for i in $(seq "$instances"); do
  start_mimicd "pg$i" --database "$database"
  ports+=("$(cat "$work/pg$i.port")")
done
learn_on "${ports[0]}"
load "one instance, PostgreSQL" "${ports[0]}"
load "$instances instances, PostgreSQL" "${ports[@]}"
