#!/usr/bin/env bash
# The scale-out profile's database: Debian's PostgreSQL in the foreground, as user postgres. On
# an empty volume it makes a cluster first: the superuser `mimic` with MIMIC_DB_PASSWORD
# (scram-sha-256 for every connection, none without a password) and the database `mimic`.
#   MIMIC_DB_PASSWORD (required)   MIMIC_DB_PORT (5432)   MIMIC_DB_LISTEN (*: every address)
set -euo pipefail
data=${PGDATA:-/var/lib/postgresql/data}
bin=$(ls -d /usr/lib/postgresql/*/bin | sort -V | tail -1)
if [[ ! -s $data/PG_VERSION ]]; then
  password=$(mktemp)
  printf '%s\n' "${MIMIC_DB_PASSWORD:?MIMIC_DB_PASSWORD is required}" >"$password"
  "$bin/initdb" -D "$data" -U mimic --pwfile="$password" -A scram-sha-256 -E UTF8 --locale=C >/dev/null
  rm -f "$password"
  echo "host all all all scram-sha-256" >>"$data/pg_hba.conf"
  echo "CREATE DATABASE mimic;" | "$bin/postgres" --single -D "$data" -j postgres >/dev/null
  echo "database: a new cluster in $data (user and database mimic)"
fi
# The socket in /tmp: /run/postgresql is made by systemd-tmpfiles on a host, not in an image.
exec "$bin/postgres" -D "$data" -p "${MIMIC_DB_PORT:-5432}" -k /tmp -c listen_addresses="${MIMIC_DB_LISTEN:-*}" \
  -c max_connections=200
