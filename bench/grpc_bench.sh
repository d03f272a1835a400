#!/usr/bin/env bash
# The gRPC face's targets, client and server on the same 2 cores (bench/grpc_load.cpp):
#   GetTrajectory unary (4 s at 100 Hz, random pairs): >= 5,000 calls/s;
#   StreamTrajectory paced at 1 kHz: setpoint send-time jitter p99 <= 1 ms over 60 s.
# Usage: bench/grpc_bench.sh [BUILD_DIR] [UNARY_SECONDS] [THREADS] [PACED_SECONDS]
set -euo pipefail
build=${1:-build/release}
seconds=${2:-10}
threads=${3:-8}
paced=${4:-60}
BENCH_GRPC=1 source "$(dirname "$0")/bench_server.sh"
for _ in $(seq 100); do [[ -s $work/grpc-port ]] && break; sleep 0.1; done
target="127.0.0.1:$(cat "$work/grpc-port")"
ticks() { awk '{print $14 + $15}' /proc/$pid/stat; }
before=$(ticks)
"$build/bench/grpc_load" unary --target "$target" --threads "$threads" --seconds "$seconds"
after=$(ticks)
echo "server CPU: $(( (after - before) * 100 / $(getconf CLK_TCK) / seconds ))% of one core (the client shares the same 2 cores)"
"$build/bench/grpc_load" paced --target "$target" --seconds "$paced"
