#!/usr/bin/env bash
# A throwaway PostgreSQL for the tests, from Debian's packages: initdb in a new /tmp folder, a
# free port on 127.0.0.1, no fsync (test data), trust auth for its own user. As root it runs as
# `nobody` (PostgreSQL refuses to run as root), so its folder is one `nobody` can reach whatever
# the build folder's permissions. `stop` ends the server by the pid in its postmaster.pid.
#   tests/support/postgres.sh start STATE   # writes STATE/url: postgresql://mimic@127.0.0.1:PORT/postgres
#   tests/support/postgres.sh stop STATE
set -euo pipefail
cmd=${1:?start or stop}
state=${2:?a folder for the url and where the cluster is}
bin=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -1)
[[ -x $bin/initdb ]] || { echo "postgres.sh: no PostgreSQL server (apt install postgresql)" >&2; exit 1; }
as_owner() { if [[ $(id -u) == 0 ]]; then runuser -u nobody -- "$@"; else "$@"; fi; }

stop() {
  [[ -f $state/cluster ]] || return 0
  local dir pid
  dir=$(cat "$state/cluster")
  if [[ -f $dir/data/postmaster.pid ]]; then
    pid=$(head -1 "$dir/data/postmaster.pid")
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$pid" 2>/dev/null; then kill -KILL "$pid"; fi
  fi
  rm -rf "$dir" "$state/cluster" "$state/url"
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
  as_owner "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 60 \
    -o "-p $port -k $dir -c listen_addresses=127.0.0.1 -c fsync=off -c synchronous_commit=off -c full_page_writes=off -c max_connections=300" \
    start >/dev/null || { cat "$dir/server.log" >&2; exit 1; }
  echo "postgresql://mimic@127.0.0.1:$port/postgres" >"$state/url"
  pid=$(head -1 "$dir/data/postmaster.pid")
  echo "postgres.sh: PostgreSQL on 127.0.0.1:$port, pid $pid, in $dir"
}

case $cmd in
  start) start ;;
  stop) stop ;;
  *) echo "postgres.sh: start or stop" >&2; exit 2 ;;
esac
