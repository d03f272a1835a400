# Sourced by the PostgreSQL benchmarks (scale_out.sh, scale_out_jobs.sh): a scratch folder $work,
# the pids of what they start in $pids (ended at exit), and a throwaway PostgreSQL in $work/pg
# (tests/support/postgres.sh; start_postgres sets $server to its URL), stopped by its pid at exit.
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  bash "$root/tests/support/postgres.sh" stop "$work/pg" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
start_postgres() {
  bash "$root/tests/support/postgres.sh" start "$work/pg" >/dev/null
  server=$(cat "$work/pg/url")
}
