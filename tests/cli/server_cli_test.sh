#!/usr/bin/env bash
# The mimic commands that talk to mimicd, against real servers on 127.0.0.1 (started and stopped
# here by process id, bounded waits): --version and version, upload --wait, demos, skills, versions, alias, trajectory,
# export, import; server errors shown as one line with a non-zero exit.
# Usage: server_cli_test.sh MIMIC MIMICD EXAMPLE_CSV
set -uo pipefail
mimic=$1
mimicd=$2
example=$3
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$work"
}
trap cleanup EXIT
passed=0
failed=0
pass() { passed=$((passed + 1)); }
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }

start_server() {  # start_server NAME -> sets URL_<NAME>
  local name=$1
  mkdir -p "$work/$name"
  "$mimicd" --port 0 --data-dir "$work/$name" --port-file "$work/$name.port" >"$work/$name.log" 2>&1 &
  pids+=($!)
  for _ in $(seq 150); do [[ -s $work/$name.port ]] && break; sleep 0.1; done
  [[ -s $work/$name.port ]] || { echo "mimicd $name did not start: $(cat "$work/$name.log")"; exit 1; }
  printf -v "URL_$name" 'http://127.0.0.1:%s' "$(cat "$work/$name.port")"
}

# expect_error NAME SUBSTRING ARGS...
expect_error() {
  local name=$1 want=$2
  shift 2
  "$mimic" "$@" >"$work/out" 2>"$work/err"
  local rc=$? lines
  # One line says what went wrong (progress lines may precede it when stderr is no terminal).
  lines=$(grep -c '^mimic: ' "$work/err")
  if [[ $rc -eq 0 ]]; then fail "$name: exit 0"; return; fi
  if [[ $lines -ne 1 ]]; then fail "$name: $lines lines: $(cat "$work/err")"; return; fi
  if ! tail -n 1 "$work/err" | grep -q '^mimic: '; then fail "$name: the error is not the last line: $(cat "$work/err")"; return; fi
  grep -qF -- "$want" "$work/err" || { fail "$name: '$want' not in $(cat "$work/err")"; return; }
  pass
}

start_server a
start_server b
S=(--server "$URL_a")

# Versions: both binaries, and the server's through mimic version (the same release).
release=$("$mimicd" --version | awk '{print $2}')
[[ $("$mimic" --version) == "mimic $release" && -n $release ]] && pass || fail "mimic --version: $("$mimic" --version)"
"$mimic" version "${S[@]}" >"$work/version" 2>&1 && grep -qx "mimic $release" "$work/version" \
  && grep -q "^mimicd $release at $URL_a (" "$work/version" && pass || fail "mimic version: $(cat "$work/version")"
curl -sf -XPOST "$URL_a/v1/libraries" -H 'Content-Type: application/json' -d '{"name":"paper"}' >/dev/null || fail "create library"

"$mimic" upload "$example" --learn paper/sponge-to-box --wait "${S[@]}" >"$work/up1" 2>/dev/null && grep -q "learned paper/sponge-to-box v1" "$work/up1" && pass || fail "upload --wait v1: $(cat "$work/up1")"
"$mimic" upload "$example" --learn paper/sponge-to-box --param bases=40 --param formulation=original --wait "${S[@]}" >"$work/up2" 2>/dev/null \
  && grep -q "recording already stored" "$work/up2" && grep -q "v2" "$work/up2" && pass || fail "upload v2: $(cat "$work/up2")"
"$mimic" demos "${S[@]}" | grep -qE '^1 +done +csv +121' && pass || fail "demos"
"$mimic" jobs --kind learn "${S[@]}" >"$work/jobs" && grep -qE '^[0-9]+ +learn +done +1 +v1$' "$work/jobs" \
  && grep -qE '^[0-9]+ +learn +done +2 +v2$' "$work/jobs" && [[ $("$mimic" jobs --demo 2 "${S[@]}" | wc -l) == 3 ]] \
  && pass || fail "jobs: $(cat "$work/jobs")"
"$mimic" skills "${S[@]}" | grep -q "sponge-to-box.*latest v2, 2 version" && pass || fail "skills"
"$mimic" versions paper/sponge-to-box "${S[@]}" | grep -qE '^2 +2 .*original' && pass || fail "versions"
"$mimic" alias paper/sponge-to-box stable 1 "${S[@]}" | grep -q "stable -> v1" && pass || fail "alias"
"$mimic" alias paper/sponge-to-box stable "${S[@]}" | grep -q "stable -> v1" && pass || fail "alias, shown"
"$mimic" trajectory paper/sponge-to-box:1 --start 0.37,-0.34,0.22 --goal 0.51,0.11,0.31 --start-velocity 0.1,0,-0.05 "${S[@]}" \
  | /usr/bin/python3 -c "import json,sys; sys.exit(0 if json.load(sys.stdin)['velocity'][0]==[0.1,0,-0.05] else 1)" \
  && pass || fail "trajectory --start-velocity"
"$mimic" skills paper "${S[@]}" | grep -q "stable->1" && pass || fail "alias listed"
"$mimic" trajectory paper/sponge-to-box@stable --start 0.37,-0.34,0.22 --goal 0.51,0.11,0.31 -o "$work/t.csv" "${S[@]}" \
  && head -1 "$work/t.csv" | grep -q '^t,x,y,z' && pass || fail "trajectory @alias csv"
"$mimic" trajectory paper/sponge-to-box:2 --start 0.37,-0.34,0.22 --goal 0.51,0.11,0.31 "${S[@]}" \
  | /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); sys.exit(0 if d['kind']=='trajectory' else 1)" && pass || fail "trajectory :N json"
# --dt and --duration reach the server as given (six fixed decimals once sent 0.0012345 as
# 0.001234, and a duration of 0.5000001 as 0.500000, shorter than the same dt: a 400).
"$mimic" trajectory paper/sponge-to-box:2 --start 0.37,-0.34,0.22 --goal 0.51,0.11,0.31 --dt 0.0012345 "${S[@]}" \
  | /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); sys.exit(0 if d['t'][1] == 0.0012345 else 1)" \
  && pass || fail "trajectory --dt sent exactly"
"$mimic" trajectory paper/sponge-to-box:2 --start 0.37,-0.34,0.22 --goal 0.51,0.11,0.31 --dt 0.5000001 --duration 0.5000001 "${S[@]}" \
  | /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); sys.exit(0 if d['t'][1] == 0.5000001 else 1)" \
  && pass || fail "trajectory --duration sent exactly"
# The end-of-trajectory options are mimic rollout's (one set, client/commands/rollout_options):
# with a 1 um tolerance the rollout settles past tau (it is not that close at tau), for at most
# --max-overtime; --stop-at-tau ends it at tau exactly. Each result needs its option to arrive.
# (The raw DMP, --limits none: within the Panda's limits a 2 s movement is slowed.)
"$mimic" trajectory paper/sponge-to-box:2 --start 0.37,-0.34,0.22 --goal 0.51,0.11,0.31 --tau 2 --dt 0.01 --goal-tolerance 0.000001 --max-overtime 0.05 --limits none "${S[@]}" \
  | /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); sys.exit(0 if 2.01 < d['t'][-1] <= 2.1 + 1e-9 else 1)" \
  && pass || fail "trajectory --tau --goal-tolerance --max-overtime sent (settles past tau, bounded)"
"$mimic" trajectory paper/sponge-to-box:2 --start 0.37,-0.34,0.22 --goal 0.51,0.11,0.31 --tau 2 --dt 0.01 --goal-tolerance 0.000001 --stop-at-tau --limits none "${S[@]}" \
  | /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); sys.exit(0 if abs(d['t'][-1] - 2) < 1e-9 else 1)" \
  && pass || fail "trajectory --stop-at-tau sent (ends at tau)"
expect_error "bad max-overtime" "max_overtime" trajectory paper/sponge-to-box:2 --start 0.37,-0.34,0.22 --goal 0.51,0.11,0.31 --max-overtime 9 "${S[@]}"
"$mimic" export paper -o "$work/paper.json" "${S[@]}" && "$mimic" import "$work/paper.json" --server "$URL_b" | grep -q "imported library paper" && pass || fail "export/import"
for who in a b; do
  url_var="URL_$who"
  "$mimic" trajectory paper/sponge-to-box@stable --start 0.5,-0.25,0.21 --goal 0.5,0.19,0.3 -o "$work/t-$who.json" --server "${!url_var}"
done
cmp -s "$work/t-a.json" "$work/t-b.json" && pass || fail "imported library gives different trajectories"

expect_error "unreachable" "cannot reach mimicd at http://127.0.0.1:1" demos --server http://127.0.0.1:1
expect_error "version, server unreachable" "cannot reach mimicd at http://127.0.0.1:1" version --server http://127.0.0.1:1
expect_error "missing skill" "HTTP 404 not_found: skill 'paper/nope' does not exist" trajectory paper/nope --start 0,0,0 --goal 1,1,1 "${S[@]}"
expect_error "missing version" "has no version 9" trajectory paper/sponge-to-box:9 --start 0,0,0 --goal 1,1,1 "${S[@]}"
expect_error "bad start" "(field start)" trajectory paper/sponge-to-box --start 0,0 --goal 1,1,1 "${S[@]}"
expect_error "bad skill ref" "expected LIB/SKILL" versions paper "${S[@]}"
expect_error "bad param" "(field bases)" upload "$example" --learn paper/x --param bases=1 "${S[@]}"
expect_error "param syntax" "--param: must be KEY=VALUE" upload "$example" --learn paper/x --param bases "${S[@]}"
expect_error "import conflict" "HTTP 409 conflict" import "$work/paper.json" --server "$URL_b"
expect_error "not a url" "--server must be an http:// or https:// URL" demos --server localhost:8080

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
