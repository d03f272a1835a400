#!/usr/bin/env bash
# The paper's experiment end to end, from a curl upload to a sponge in the box:
#   1. a mimicd: the one at --server URL (the containers), or one started here on 127.0.0.1 with
#      an ephemeral port and a temporary data folder (CI, natively);
#   2. the paper's demonstration synthesized (mimic synth) and uploaded with curl in each input
#      format (Open3D zip, TUM tar.gz, RealSense .bag from the independent writer, CSV trajectory),
#      each learning paper/sponge-to-box;
#   3. the jobs polled to the end, their quality reports checked, a second version learned with
#      other parameters, alias `stable` set, versions listed;
#   4. for the paper's three new start/goal pairs, trajectories fetched with curl: each ends
#      within 1 mm of its goal, keeps the demo's orientation profile and grasp timing, and
#      `mimic execute` succeeds with it in the paper scene;
#   5. reliability, on servers started here: kill -9 during an extraction, restart, the job
#      completes and everything earlier is intact (PRAGMA integrity_check); export -> import into
#      a second server gives byte-identical trajectories;
#   6. everything it started stopped by process id; the whole run bounded in time.
#
# Usage: tests/e2e/run.sh [--server URL] [--mimic PATH] [--mimicd PATH]
# (defaults: MIMIC_E2E_SERVER, and the binaries of build/release; MIMIC_E2E_TIMEOUT seconds, 900).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
server_url=${MIMIC_E2E_SERVER:-}
mimic=$root/build/release/client/mimic
mimicd=$root/build/release/server/mimicd
while (($#)); do
  case $1 in
    --server) server_url=$2; shift 2 ;;
    --mimic) mimic=$2; shift 2 ;;
    --mimicd) mimicd=$2; shift 2 ;;
    *) echo "e2e: unknown argument $1" >&2; exit 2 ;;
  esac
done
py=/usr/bin/python3
deadline=$((SECONDS + ${MIMIC_E2E_TIMEOUT:-900}))
work=$(mktemp -d "${TMPDIR:-/tmp}/mimic-e2e.XXXXXX")
pids=()
failures=0

cleanup() {
  local pid
  for pid in "${pids[@]}"; do
    kill "$pid" 2>/dev/null || true
  done
  for pid in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  rm -rf "$work"
}
trap cleanup EXIT

say() { printf '%s\n' "$*"; }
ok() { say "ok   $*"; }
fail() { say "FAIL $*"; failures=$((failures + 1)); }
check() {  # check "what" command...
  local what=$1
  shift
  if "$@"; then ok "$what"; else fail "$what"; fi
}
in_time() { ((SECONDS < deadline)) || { say "FAIL e2e ran out of time"; exit 1; }; }
# json FILE EXPR: evaluates a Python expression over the document d.
json() { "$py" -c 'import json, sys; d = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"; }

# http METHOD URL OUT [curl args...]: the status code on stdout, the body in OUT.
http() {
  local method=$1 url=$2 out=$3
  shift 3
  curl -sS --max-time 120 -X "$method" -o "$out" -w '%{http_code}' "$@" "$url"
}

# start_server DATA_DIR: starts mimicd on an ephemeral port; sets $started_url and $started_pid.
start_server() {
  local dir=$1
  mkdir -p "$dir"
  rm -f "$dir/port"
  "$mimicd" --port 0 --port-file "$dir/port" --data-dir "$dir" >>"$dir.log" 2>&1 &
  started_pid=$!
  pids+=("$started_pid")
  for _ in $(seq 1 150); do
    [[ -s $dir/port ]] && break
    kill -0 "$started_pid" 2>/dev/null || { say "FAIL mimicd did not start: $(tail -3 "$dir.log")"; exit 1; }
    sleep 0.1
  done
  [[ -s $dir/port ]] || { say "FAIL mimicd gave no port"; exit 1; }
  started_url=http://127.0.0.1:$(cat "$dir/port")
}

stop_server() {  # stop_server PID: SIGTERM, then wait (bounded)
  local pid=$1
  kill "$pid" 2>/dev/null || true
  for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  kill -9 "$pid" 2>/dev/null || true
}

# wait_job URL ID: polls GET /v1/jobs/ID until done or failed (bounded); prints the final state.
wait_job() {
  local url=$1 id=$2 state
  for _ in $(seq 1 600); do
    in_time
    http GET "$url/v1/jobs/$id" "$work/job.json" >/dev/null || true
    state=$(json "$work/job.json" 'd.get("state")' 2>/dev/null || echo unknown)
    if [[ $state == done || $state == failed ]]; then
      echo "$state"
      return 0
    fi
    sleep 0.5
  done
  echo timeout
}

# --- 1. the server -------------------------------------------------------------------------
if [[ -z $server_url ]]; then
  start_server "$work/main"
  server_url=$started_url
  say "e2e: mimicd started here at $server_url (pid $started_pid)"
else
  say "e2e: against $server_url"
fi
S=$server_url
for _ in $(seq 1 120); do
  [[ $(http GET "$S/healthz" "$work/health.json" || true) == 200 ]] && break
  sleep 0.5
done
check "the server answers /healthz" test "$(http GET "$S/healthz" "$work/health.json")" = 200

# --- 2. the demonstration in each format, uploaded with curl ---------------------------------
noise=(--fps 10 --depth-noise 2 --holes 0.05 --tremor 1 --seed 7)
"$mimic" synth paper "$work/open3d.zip" "${noise[@]}" >/dev/null
"$mimic" synth paper "$work/tum.tar.gz" --layout tum "${noise[@]}" >/dev/null
"$mimic" synth paper "$work/raw" --layout raw "${noise[@]}" >/dev/null
"$py" "$root/tests/recording/write_bag.py" "$work/raw" "$work/paper.bag" --compression lz4
cp "$work/raw/trajectory.csv" "$work/paper.csv"
ok "synthesized the paper demo: Open3D zip, TUM tar.gz, RealSense .bag, CSV trajectory"

code=$(http POST "$S/v1/libraries" "$work/lib.json" -H 'Content-Type: application/json' -d '{"name": "paper"}')
check "library paper created (HTTP $code)" test "$code" = 201

declare -A demo_of job_of
upload() {  # upload NAME FILE CONTENT_TYPE: no learning parameter, the defaults are the product
  local name=$1 file=$2 type=$3 code
  code=$(http POST "$S/v1/demos?name=$name&learn=paper/sponge-to-box" "$work/up-$name.json" \
    -H "Content-Type: $type" --data-binary "@$file")
  check "upload $name with curl (HTTP $code)" test "$code" = 202
  demo_of[$name]=$(json "$work/up-$name.json" 'd["demo"]["id"]')
  job_of[$name]=$(json "$work/up-$name.json" 'd["job"]["id"]')
}
upload open3d "$work/open3d.zip" application/zip
upload tum "$work/tum.tar.gz" application/gzip
upload bag "$work/paper.bag" application/x-rosbag
upload csv "$work/paper.csv" text/csv

# --- 3. jobs, quality reports, a second version, the alias ---------------------------------
declare -A version_of
for name in open3d tum bag csv; do
  state=$(wait_job "$S" "${job_of[$name]}")
  check "$name: extraction job done ($state)" test "$state" = done
  next=$(json "$work/job.json" 'd.get("next_job")')
  state=$(wait_job "$S" "$next")
  check "$name: learn job done ($state)" test "$state" = done
  version_of[$name]=$(json "$work/job.json" 'd.get("result_version")')
  http GET "$S/v1/demos/${demo_of[$name]}" "$work/demo-$name.json" >/dev/null
  if [[ $name == csv ]]; then
    check "csv: quality report of a trajectory demo" \
      test "$(json "$work/demo-csv.json" 'd["report"]["source"] == "trajectory_csv" and d["report"]["frames_total"] >= 60')" = True
  else
    check "$name: the hand in every frame, kept with depth in >= 95 % ($(json "$work/demo-$name.json" 'd["report"]'))" \
      test "$(json "$work/demo-$name.json" '(lambda r: r["frames_with_hand"] == r["frames_total"] >= 60 and r["frames_kept"] >= 0.95 * r["frames_total"])(d["report"])')" = True
  fi
done
code=$(http POST "$S/v1/libraries/paper/skills/sponge-to-box/versions" "$work/v2.json" -H 'Content-Type: application/json' \
  -d "{\"demo\": ${demo_of[open3d]}, \"params\": {\"bases\": 50}}")
check "a second version with other parameters requested (HTTP $code)" test "$code" = 202
state=$(wait_job "$S" "$(json "$work/v2.json" 'd["job"]["id"]')")
check "the second version learned ($state)" test "$state" = done
stable=${version_of[open3d]}
code=$(http PUT "$S/v1/libraries/paper/skills/sponge-to-box/aliases/stable" "$work/alias.json" \
  -H 'Content-Type: application/json' -d "{\"version\": $stable}")
check "alias stable -> v$stable (HTTP $code)" test "$code" = 200
http GET "$S/v1/libraries/paper/skills/sponge-to-box/versions" "$work/versions.json" >/dev/null
check "five versions listed" test "$(json "$work/versions.json" 'len(d["versions"])')" = 5

# --- 4. the three new start/goal pairs -----------------------------------------------------
http GET "$S/v1/libraries/paper/skills/sponge-to-box/versions/$stable?include_skill=true" "$work/stable.json" >/dev/null
own_start=$(json "$work/stable.json" '",".join(repr(v) for v in d["skill_document"]["position"]["start"])')
own_goal=$(json "$work/stable.json" '",".join(repr(v) for v in d["skill_document"]["position"]["goal"])')
tau=$(json "$work/stable.json" 'd["skill_document"]["tau"]')
http GET "$S/v1/libraries/paper/skills/sponge-to-box/trajectory?start=$own_start&goal=$own_goal&alias=stable&format=json" \
  "$work/own.json" >/dev/null
pairs=("0.37,-0.34,0.22 0.51,0.11,0.31" "0.50,-0.25,0.21 0.50,0.19,0.30" "0.55,-0.34,0.28 0.50,0.28,0.32")
i=0
for pair in "${pairs[@]}"; do
  in_time
  read -r start goal <<<"$pair"
  code=$(http GET "$S/v1/libraries/paper/skills/sponge-to-box/trajectory?start=$start&goal=$goal&alias=stable&format=json" \
    "$work/pair$i.json")
  check "pair $i: trajectory fetched with curl (HTTP $code)" test "$code" = 200
  verdict=$("$py" "$here/check_trajectory.py" "$work/pair$i.json" "$work/own.json" "$goal" "$tau")
  check "pair $i: $verdict" test "${verdict%%:*}" = ok
  if "$mimic" execute --trajectory "$work/pair$i.json" --scene paper --report "$work/exec$i.json" \
    --plot "$work/exec$i.svg" >"$work/exec$i.txt" 2>&1; then
    ok "pair $i: mimic execute: $(tr '\n' ' ' <"$work/exec$i.txt")"
  else
    fail "pair $i: mimic execute: $(tr '\n' ' ' <"$work/exec$i.txt")"
  fi
  i=$((i + 1))
done

# --- 5. reliability, on servers of our own -------------------------------------------------
start_server "$work/a"
A=$started_url
a_pid=$started_pid
http POST "$A/v1/libraries" "$work/a-lib.json" -H 'Content-Type: application/json' -d '{"name": "paper"}' >/dev/null
http POST "$A/v1/demos?name=csv&learn=paper/sponge-to-box" "$work/a-up1.json" -H 'Content-Type: text/csv' \
  --data-binary "@$work/paper.csv" >/dev/null
state=$(wait_job "$A" "$(json "$work/a-up1.json" 'd["job"]["id"]')")
state=$(wait_job "$A" "$(json "$work/job.json" 'd["next_job"]')")
check "reliability: a first version on server A ($state)" test "$state" = done
http PUT "$A/v1/libraries/paper/skills/sponge-to-box/aliases/stable" "$work/a-alias.json" -H 'Content-Type: application/json' \
  -d '{"version": 1}' >/dev/null
http POST "$A/v1/demos?name=video&learn=paper/sponge-to-box" "$work/a-up2.json" \
  -H 'Content-Type: application/zip' --data-binary "@$work/open3d.zip" >/dev/null
video_job=$(json "$work/a-up2.json" 'd["job"]["id"]')
running=no
for _ in $(seq 1 400); do
  http GET "$A/v1/jobs/$video_job" "$work/a-job.json" >/dev/null || true
  [[ $(json "$work/a-job.json" 'd.get("state")') == running ]] && { running=yes; break; }
  sleep 0.05
done
check "reliability: the extraction is running when the server is killed" test "$running" = yes
kill -9 "$a_pid"
for _ in $(seq 1 100); do kill -0 "$a_pid" 2>/dev/null || break; sleep 0.05; done
check "reliability: kill -9 ended server A" bash -c "! kill -0 $a_pid 2>/dev/null"
start_server "$work/a"
A=$started_url
a_pid=$started_pid
state=$(wait_job "$A" "$video_job")
check "reliability: after the restart the interrupted extraction completes ($state)" test "$state" = done
state=$(wait_job "$A" "$(json "$work/job.json" 'd["next_job"]')")
check "reliability: and its learn job ($state)" test "$state" = done
http GET "$A/v1/libraries/paper/skills/sponge-to-box/versions" "$work/a-versions.json" >/dev/null
http GET "$A/v1/libraries/paper/skills/sponge-to-box" "$work/a-skill.json" >/dev/null
http GET "$A/v1/demos" "$work/a-demos.json" >/dev/null
check "reliability: both demos, both versions and alias stable -> 1 intact" test \
  "$(json "$work/a-versions.json" 'len(d["versions"])'):$(json "$work/a-demos.json" 'len(d["demos"])'):$(json "$work/a-skill.json" 'd["aliases"].get("stable")')" = "2:2:1"
integrity=$(sqlite3 "file:$work/a/mimic.db?mode=ro" "PRAGMA integrity_check" 2>&1)
check "reliability: PRAGMA integrity_check ($integrity)" test "$integrity" = ok
http GET "$A/v1/libraries/paper/export" "$work/export.json" >/dev/null
start_server "$work/b"
B=$started_url
code=$(http POST "$B/v1/libraries/import" "$work/b-import.json" -H 'Content-Type: application/json' --data-binary "@$work/export.json")
check "reliability: the export imports into a fresh server (HTTP $code)" test "$code" = 201
same=yes
for pair in "${pairs[@]}"; do
  read -r start goal <<<"$pair"
  for selector in alias=stable version=2; do
    q="start=$start&goal=$goal&$selector&format=json"
    http GET "$A/v1/libraries/paper/skills/sponge-to-box/trajectory?$q" "$work/ta.json" >/dev/null
    http GET "$B/v1/libraries/paper/skills/sponge-to-box/trajectory?$q" "$work/tb.json" >/dev/null
    cmp -s "$work/ta.json" "$work/tb.json" && [[ -s $work/ta.json ]] || same=no
  done
done
check "reliability: export -> import serves byte-identical trajectories (3 pairs x 2 versions)" test "$same" = yes

# --- 6. done -------------------------------------------------------------------------------
say "e2e: $failures failure(s) in $SECONDS s"
((failures == 0))
