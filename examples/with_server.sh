#!/usr/bin/env bash
# For the examples.05_call_the_server test: runs COMMAND... against a fresh mimicd on 127.0.0.1
# (a free port, a scratch data folder), then stops that server by its process id.
# Usage: with_server.sh MIMICD EXAMPLE ARGS...: runs EXAMPLE http://127.0.0.1:PORT ARGS...
set -uo pipefail
mimicd=$1
example=$2
shift 2
work=$(mktemp -d)
mkdir -p "$work/data"
"$mimicd" --port 0 --data-dir "$work/data" --port-file "$work/port" >"$work/log" 2>&1 &
pid=$!
cleanup() {
  kill "$pid" 2>/dev/null
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -9 "$pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
for _ in $(seq 150); do [[ -s $work/port ]] && break; sleep 0.1; done
[[ -s $work/port ]] || { echo "mimicd did not start: $(cat "$work/log")"; exit 1; }
"$example" "http://127.0.0.1:$(cat "$work/port")" "$@"
