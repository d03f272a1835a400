# Sourced by the load benchmarks: starts mimicd from $build on 127.0.0.1 (a free port, a scratch
# data folder, stopped and removed at exit), learns the example skill as bench/pick, and writes
# $work/targets: 512 trajectory requests (4 s at 100 Hz) for random start/goal pairs.
# Sets work, pid, url.
work=$(mktemp -d)
"$build/server/mimicd" --port 0 --data-dir "$work/data" --port-file "$work/port" --threads "${MIMIC_THREADS:-2}" >"$work/log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do [[ -s $work/port ]] && break; sleep 0.1; done
url="http://127.0.0.1:$(cat "$work/port")"
curl -sf -XPOST "$url/v1/libraries" -H 'Content-Type: application/json' -d '{"name":"bench"}' >/dev/null
"$build/client/mimic" upload examples/pick-and-place.csv --learn bench/pick --wait --server "$url" >/dev/null
/usr/bin/python3 - "$work/targets" <<'PY'
import random, sys
random.seed(1)
with open(sys.argv[1], "w") as f:
    for _ in range(512):
        s = [random.uniform(0.35, 0.55), random.uniform(-0.35, -0.25), random.uniform(0.2, 0.3)]
        g = [random.uniform(0.45, 0.55), random.uniform(0.1, 0.3), random.uniform(0.28, 0.34)]
        fmt = lambda p: ",".join(f"{v:.4f}" for v in p)
        f.write(f"/v1/libraries/bench/skills/pick/trajectory?start={fmt(s)}&goal={fmt(g)}&duration=4&dt=0.01&continue_past_tau=false\n")
PY
