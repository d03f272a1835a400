# Sourced by the load benchmarks: starts mimicd from $build on 127.0.0.1 (a free port, a scratch
# data folder, stopped and removed at exit), learns the example skill as bench/pick, and writes
# $work/targets: 512 trajectory requests (4 s at 100 Hz) for random start/goal pairs (with
# OBSTACLES=N, N obstacles in each; SPREAD=1, each with its spread; VIA=1, a via-point in each:
# bench/write_targets.py). DEMOS=5 (implied by SPREAD and VIA) learns bench/pick from five
# variations of the example (bench/learn_from_variants.py): a version with a distribution.
# Sets work, pid, url; with BENCH_GRPC=1 the gRPC face listens too (its port in $work/grpc-port).
work=$(mktemp -d)
# BENCH_GRPC=1: the gRPC face too, its port in $work/grpc-port.
grpc_args=()
[[ -n ${BENCH_GRPC:-} ]] && grpc_args=(--grpc-port 0 --grpc-port-file "$work/grpc-port")
"$build/server/mimicd" --port 0 --data-dir "$work/data" --port-file "$work/port" --threads "${MIMIC_THREADS:-2}" "${grpc_args[@]}" >"$work/log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do [[ -s $work/port ]] && break; sleep 0.1; done
url="http://127.0.0.1:$(cat "$work/port")"
curl -sf -XPOST "$url/v1/libraries" -H 'Content-Type: application/json' -d '{"name":"bench"}' >/dev/null
if [[ -n ${DEMOS:-}${SPREAD:-}${VIA:-} ]]; then  # a version from five variations: one with a distribution
  /usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/learn_from_variants.py" "$url" examples/pick-and-place.csv bench/pick >/dev/null
else
  "$build/client/mimic" upload examples/pick-and-place.csv --learn bench/pick --wait --server "$url" >/dev/null
fi
/usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/write_targets.py" "$work/targets" "${OBSTACLES:-0}"
