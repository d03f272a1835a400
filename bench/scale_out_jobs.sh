#!/usr/bin/env bash
# Extraction throughput (issue: scale-out): JOBS uploads of the paper's synthesized RGB-D
# demonstration (mimic synth paper, 104 frames), each its own demo and extraction job, done by
# one mimicd on PostgreSQL and then by INSTANCES of them on one database and recordings folder
# (the uploads spread round-robin). Prints the wall time until every job is done, and jobs/min.
# Extraction is CPU-bound: on 2 cores more instances share the same cores.
# Usage: bench/scale_out_jobs.sh [BUILD_DIR] [JOBS] [INSTANCES]
set -euo pipefail
build=${1:-build/release}
jobs=${2:-6}
instances=${3:-3}
source "$(dirname "$0")/postgres_bench.sh"

"$build/client/mimic" synth paper "$work/paper.zip" >/dev/null
start_postgres

run() {  # run N: N instances on a new database; the wall time of $jobs extractions
  local n=$1 db=bench_$1 ports=() i start
  psql "$server" -q -c "CREATE DATABASE $db"
  for i in $(seq "$n"); do
    "$build/server/mimicd" --port 0 --data-dir "$work/d$n-$i" --port-file "$work/p$n-$i" --database "${server%/*}/$db" \
      --recordings-dir "$work/rec$n" >"$work/log$n-$i" 2>&1 &
    pids+=($!)
    for _ in $(seq 100); do [[ -s $work/p$n-$i ]] && break; sleep 0.1; done
    ports+=("$(cat "$work/p$n-$i")")
  done
  start=$(date +%s.%N)
  local ids=()
  for i in $(seq "$jobs"); do
    local port=${ports[$(((i - 1) % n))]}
    ids+=("$(curl -sf -XPOST "http://127.0.0.1:$port/v1/demos?name=d$i" -H 'Content-Type: application/zip' \
      --data-binary @"$work/paper.zip" | /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["job"]["id"])')")
  done
  for id in "${ids[@]}"; do
    for _ in $(seq 6000); do  # 10 min at most
      state=$(curl -sf "http://127.0.0.1:${ports[0]}/v1/jobs/$id" | /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["state"])')
      [[ $state == failed ]] && { echo "scale_out_jobs: job $id failed" >&2; exit 1; }
      [[ $state == done ]] && break
      sleep 0.1
    done
  done
  local took
  took=$(echo "$(date +%s.%N) - $start" | bc)
  printf '%d instance(s): %d extractions in %.1f s (%.1f jobs/min)\n' "$n" "$jobs" "$took" "$(echo "$jobs * 60 / $took" | bc -l)"
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  pids=()
}

run 1
run "$instances"
