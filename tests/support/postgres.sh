#!/usr/bin/env bash
# A throwaway PostgreSQL for the tests, from Debian's packages: initdb in a new /tmp folder, a
# free port on 127.0.0.1, no fsync (test data), trust auth for its own user. As root it runs as
# `nobody` (PostgreSQL refuses to run as root), so its folder is one `nobody` can reach whatever
# the build folder's permissions. `stop` ends the server by the pid in its postmaster.pid.
#   tests/support/postgres.sh start STATE   # writes STATE/url: postgresql://mimic@127.0.0.1:PORT/postgres
#   tests/support/postgres.sh restart STATE [SECONDS_DOWN]  # the same cluster and port: stopped by
#                                           # its pid, started again (after SECONDS_DOWN, default 0)
#   tests/support/postgres.sh stop STATE
set -euo pipefail
cmd=${1:?start, restart or stop}
state=${2:?a folder for the url and where the cluster is}
bin=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -1)
[[ -x $bin/initdb ]] || { echo "postgres.sh: no PostgreSQL server (apt install postgresql)" >&2; exit 1; }
as_owner() { if [[ $(id -u) == 0 ]]; then runuser -u nobody -- "$@"; else "$@"; fi; }

# SIGINT (a fast shutdown: sessions are cut, as when a database server goes down), by the pid in
# postmaster.pid; SIGKILL when it has not ended within 10 s.
halt() {
  local dir=$1 pid
  [[ -f $dir/data/postmaster.pid ]] || return 0
  pid=$(head -1 "$dir/data/postmaster.pid")
  kill -INT "$pid" 2>/dev/null || true
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$pid" 2>/dev/null; then kill -KILL "$pid"; fi
}

launch() {  # launch DIR PORT
  as_owner "$bin/pg_ctl" -D "$1/data" -l "$1/server.log" -w -t 60 \
    -o "-p $2 -k $1 -c listen_addresses=127.0.0.1 -c fsync=off -c synchronous_commit=off -c full_page_writes=off -c max_connections=300" \
    start >/dev/null || { cat "$1/server.log" >&2; exit 1; }
}

stop() {
  [[ -f $state/cluster ]] || return 0
  local dir
  dir=$(cat "$state/cluster")
  halt "$dir"
  rm -rf "$dir" "$state/cluster" "$state/url" "$state/port"
}

restart() {
  [[ -f $state/cluster && -f $state/port ]] || { echo "postgres.sh: no cluster in $state" >&2; exit 1; }
  local dir
  dir=$(cat "$state/cluster")
  halt "$dir"
  sleep "${1:-0}"
  launch "$dir" "$(cat "$state/port")"
}

start() {
  mkdir -p "$state"
  stop  # a cluster a killed run left behind
  local dir port pid
  dir=$(mktemp -d /tmp/mimic-postgres.XXXXXX)
  echo "$dir" >"$state/cluster"
  if [[ $(id -u) == 0 ]]; then chown nobody "$dir"; fi
  as_owner "$bin/initdb" -D "$dir/data" -U mimic -A trust -E UTF8 --locale=C --no-sync >"$dir/initdb.log" 2>&1 ||
    { cat "$dir/initdb.log" >&2; exit 1; }
  port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  launch "$dir" "$port"
  echo "$port" >"$state/port"
  echo "postgresql://mimic@127.0.0.1:$port/postgres" >"$state/url"
  pid=$(head -1 "$dir/data/postmaster.pid")
  echo "postgres.sh: PostgreSQL on 127.0.0.1:$port, pid $pid, in $dir"
}

case $cmd in
  start) start ;;
  restart) restart "${3:-0}" ;;
  stop) stop ;;
  *) echo "postgres.sh: start, restart or stop" >&2; exit 2 ;;
esac
