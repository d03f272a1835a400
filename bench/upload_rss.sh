#!/usr/bin/env bash
# Upload memory: a 1 GiB recording streamed to mimicd with curl. Target: the server's peak RSS
# grows by <= 50 MB (the body goes to disk chunk by chunk, never into memory). The bytes are
# random, so the extraction job that follows fails at once: this measures the upload alone.
# Usage: bench/upload_rss.sh [BUILD_DIR] [SIZE_MIB]
set -euo pipefail
build=${1:-build/release}
mib=${2:-1024}
work=$(mktemp -d)
"$build/server/mimicd" --port 0 --data-dir "$work/data" --port-file "$work/port" >"$work/log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do [[ -s $work/port ]] && break; sleep 0.1; done
url="http://127.0.0.1:$(cat "$work/port")"
head -c "$((mib * 1024 * 1024))" /dev/urandom >"$work/recording.bin"
curl -sf "$url/healthz" >/dev/null
hwm() { grep VmHWM /proc/$pid/status | awk '{print $2}'; }
before=$(hwm)
start=$(date +%s.%N)
code=$(curl -sS -X POST -H 'Content-Type: text/csv' -T "$work/recording.bin" "$url/v1/demos?format=csv" -o "$work/reply" -w '%{http_code}')
[[ $code == 202 ]] || { echo "upload failed: HTTP $code $(cat "$work/reply")"; exit 1; }
end=$(date +%s.%N)
after=$(hwm)
echo "uploaded ${mib} MiB in $(echo "$end - $start" | bc) s; stored as $(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['recording']['sha256'][:16])" "$work/reply")..."
echo "server peak RSS: before ${before} kB, after ${after} kB, growth $(( (after - before) / 1024 )) MB"
