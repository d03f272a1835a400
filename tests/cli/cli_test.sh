#!/usr/bin/env bash
# The mimic CLI end to end: learn and rollout work; every bad input gives one readable line on
# stderr, a non-zero exit, and writes nothing (an existing output file is left as it was).
# Usage: cli_test.sh MIMIC_BINARY EXAMPLE_CSV
set -uo pipefail
mimic=$1
example=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

pass() { passed=$((passed + 1)); }
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }

# expect_error NAME EXPECTED_SUBSTRING OUTPUT_FILE -- ARGS...
expect_error() {
  local name=$1 want=$2 output=$3
  shift 4
  local before=""
  [[ -e $output ]] && before=$(sha256sum "$output")
  "$mimic" "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  if [[ $rc -eq 0 ]]; then fail "$name: exit 0"; return; fi
  if [[ $lines -ne 1 ]]; then fail "$name: $lines lines on stderr: $(cat "$work/stderr")"; return; fi
  if ! grep -qF -- "$want" "$work/stderr"; then fail "$name: '$want' not in: $(cat "$work/stderr")"; return; fi
  if [[ -n $before ]]; then
    [[ $(sha256sum "$output") == "$before" ]] || { fail "$name: $output was changed"; return; }
  elif [[ -e $output ]]; then
    fail "$name: $output was written"; return
  fi
  ls "$work" | grep -q '\.tmp-' && { fail "$name: a temporary file was left behind"; return; }
  pass
}

# --- happy path -------------------------------------------------------------------------------
if "$mimic" learn "$example" -o "$work/skill.json" 2>"$work/stderr" && [[ -s $work/skill.json ]]; then pass; else fail "learn: $(cat "$work/stderr")"; fi
if "$mimic" rollout "$work/skill.json" --start 0.37,-0.34,0.22 --goal 0.51,0.11,0.31 -o "$work/t.csv" 2>"$work/stderr" \
   && head -1 "$work/t.csv" | grep -q '^t,x,y,z,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,wx,wy,wz,gripper$'; then
  last=$(tail -1 "$work/t.csv")
  # Ends within 1 mm of the goal.
  if /usr/bin/python3 -c "import sys,math; r=[float(v) for v in sys.argv[1].split(',')]; sys.exit(0 if math.dist(r[1:4],[0.51,0.11,0.31])<1e-3 else 1)" "$last"; then pass; else fail "rollout does not end at the goal: $last"; fi
else
  fail "rollout csv: $(cat "$work/stderr")"
fi
if "$mimic" rollout "$work/skill.json" --start 0.37,-0.34,0.22 --format json >"$work/t.json" 2>/dev/null \
   && /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d['kind']=='trajectory' and len(d['t'])>10 else 1)" "$work/t.json"; then pass; else fail "rollout json to stdout"; fi
# Replanning from a moving state: the first sample has the given velocity (columns vx, vy, vz).
"$mimic" rollout "$work/skill.json" --start 0.37,-0.34,0.22 --start-velocity 0.1,0,-0.05 -o "$work/moving.csv" 2>/dev/null \
  && [[ $(sed -n 2p "$work/moving.csv" | cut -d, -f5-7) == "0.1,0,-0.05" ]] && pass || fail "rollout --start-velocity: $(sed -n 2p "$work/moving.csv")"
"$mimic" learn "$example" --bases 12 --formulation original --orientation dmp -o "$work/skill2.json" 2>/dev/null \
  && /usr/bin/python3 -c "import json,sys; p=json.load(open(sys.argv[1]))['params']; sys.exit(0 if p['bases']==12 and p['formulation']=='original' and p['orientation']=='dmp' else 1)" "$work/skill2.json" \
  && pass || fail "learn options are not applied"

# A trajectory is learned as given: no filter unless asked, the error against the CSV itself.
"$mimic" learn "$example" -o "$work/skill-given.json" 2>"$work/stderr" \
  && grep -q "against the demo as given" "$work/stderr" && ! grep -q "filtered" "$work/stderr" \
  && /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); sys.exit(0 if s['params']['filter_window']==1 and 'filtered_reproduction_rmse' not in s['quality'] and s['quality']['reproduction_rmse']<3e-3 else 1)" "$work/skill-given.json" \
  && pass || fail "a CSV is learned as given: $(cat "$work/stderr")"
"$mimic" learn "$example" --filter-window 10 -o "$work/skill-filtered.json" 2>"$work/stderr" \
  && grep -q "10-sample mean filtered demo" "$work/stderr" \
  && /usr/bin/python3 -c "import json,sys; q=json.load(open(sys.argv[1]))['quality']; sys.exit(0 if q['filtered_reproduction_rmse']<q['reproduction_rmse'] else 1)" "$work/skill-filtered.json" \
  && pass || fail "a filtered CSV reports both errors: $(cat "$work/stderr")"

# A hand track (JSON) learns too: gaps filled, smoothed, grasp thresholded from thumb-index distance.
/usr/bin/python3 - "$work/track.json" <<'PY'
import json, math, sys
samples = []
for i in range(91):
    t = i / 30
    u = t / 3
    mj = u ** 3 * (10 - 15 * u + 6 * u * u)
    yaw = 0.7 * (1 - mj)
    s = {"t": t, "valid": i not in (40, 41, 42), "interpolated": False}
    if s["valid"]:
        hand = [math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)]
        c = math.cos(math.pi / 4)
        grip = [hand[0] * c, -hand[3] * c, hand[0] * c, hand[3] * c]  # hand * q_y(pi/2)
        s.update({"wrist": [0.4 + 0.1 * mj, -0.3 + 0.5 * mj, 0.2 + 0.1 * math.sin(math.pi * u) ** 2],
                  "hand": hand, "gripper": grip, "euler": {"yaw": yaw, "pitch": 0, "roll": 0},
                  "thumb_index": 0.03 if 0.2 < u < 0.8 else 0.15, "grasp": 0.2 < u < 0.8})
    samples.append(s)
json.dump({"kind": "hand_track", "schema_version": 1, "orientation_feature": "paper", "grasp_threshold": 0.1,
           "filter_window": 1, "samples": samples}, open(sys.argv[1], "w"))
PY
"$mimic" learn "$work/track.json" -o "$work/skill-track.json" 2>/dev/null \
  && /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); g=s['gripper']; q=s['quality']; p=s['params']; sys.exit(0 if s['demo_samples']==91 and len(g['events'])==2 and q['filtered_reproduction_rmse']<1e-3 and q['reproduction_rmse']<3e-3 and p['filter_window']==10 and p['orientation_feature']=='paper' else 1)" "$work/skill-track.json" \
  && pass || fail "learn from a hand track (the paper's filter, the track's own orientation feature, both errors reported)"
/usr/bin/python3 -c "
import json,sys
d=json.load(open(sys.argv[1])); d['samples'][60]['t']=0.1; json.dump(d,open(sys.argv[2],'w'))" "$work/track.json" "$work/track-bad.json"

# --json: one JSON document on stdout, for scripts.
# json_has FILE KEY...: FILE is one JSON object with every KEY.
json_has() {
  /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if all(k in d for k in sys.argv[2:]) else 1)" "$@"
}
"$mimic" learn "$example" -o "$work/skill-j.json" --json >"$work/j" 2>/dev/null && json_has "$work/j" skill tau quality demo_samples \
  && pass || fail "learn --json: $(cat "$work/j")"
"$mimic" rollout "$work/skill.json" --start 0.37,-0.34,0.22 -o "$work/tj.csv" --json >"$work/j" 2>/dev/null \
  && json_has "$work/j" trajectory samples duration goal_distance reached_goal && pass || fail "rollout --json: $(cat "$work/j")"
"$mimic" --json execute --trajectory "$work/tj.csv" --scene none >"$work/j" 2>/dev/null && json_has "$work/j" position_rms_mm \
  && pass || fail "execute --json: $(cat "$work/j")"
"$mimic" rollout "$work/skill.json" --start 0.37,-0.34,0.22 --start-time 0.5 --segment 0.2 --limits none -o "$work/window.csv" 2>/dev/null \
  && [[ $(sed -n 2p "$work/window.csv" | cut -d, -f1) == 0.5 && $(wc -l <"$work/window.csv") -eq 22 ]] \
  && pass || fail "rollout --start-time --segment: $(head -3 "$work/window.csv")"
"$mimic" synth random "$work/synth.zip" --duration 1 --json >"$work/j" 2>/dev/null && json_has "$work/j" recording frames fps \
  && pass || fail "synth --json: $(cat "$work/j")"

# --- bad input: one line, non-zero exit, nothing written -----------------------------------------
printf 't,x,y,z\n0,0.1,0.2,0.3\n0.1,0.1,oops,0.3\n' >"$work/malformed.csv"
expect_error "malformed csv" "line 3, column y" "$work/out.json" -- learn "$work/malformed.csv" -o "$work/out.json"
printf '0,0.1,0.2,0.3\n0.2,0.1,0.2,0.3\n0.1,0.1,0.2,0.3\n' >"$work/backwards.csv"
expect_error "time not increasing" "line 3: time 0.1 does not increase" "$work/out.json" -- learn "$work/backwards.csv" -o "$work/out.json"
printf '0,0.1,0.2,0.3\n0.1,nan,0.2,0.3\n' >"$work/nan.csv"
expect_error "nan" "line 2, column x: must be finite" "$work/out.json" -- learn "$work/nan.csv" -o "$work/out.json"
printf '0,0.1,0.2,0.3\n0.1,inf,0.2,0.3\n' >"$work/inf.csv"
expect_error "inf" "must be finite" "$work/out.json" -- learn "$work/inf.csv" -o "$work/out.json"
head -12 "$example" >"$work/short.csv"
expect_error "fewer samples than bases" "fewer than the 30 basis functions" "$work/out.json" -- learn "$work/short.csv" -o "$work/out.json"
expect_error "bad param" "params.bases" "$work/out.json" -- learn "$example" --bases 1 -o "$work/out.json"
expect_error "bad enum" "params.formulation: must be one of" "$work/out.json" -- learn "$example" --formulation pastor -o "$work/out.json"
expect_error "unknown option" "--bogus" "$work/out.json" -- learn "$example" --bogus -o "$work/out.json"
expect_error "missing file" "cannot read" "$work/out.json" -- learn "$work/nope.csv" -o "$work/out.json"
expect_error "start == goal, original form" "start and goal coincide" "$work/out.csv" -- rollout "$work/skill2.json" --start 0.4,0.1,0.3 --goal 0.4,0.1,0.3 -o "$work/out.csv"
expect_error "bad point" "--start: expected x,y,z" "$work/out.csv" -- rollout "$work/skill.json" --start 0.4,0.1 -o "$work/out.csv"
expect_error "nan point" "--goal: expected x,y,z" "$work/out.csv" -- rollout "$work/skill.json" --start 0.4,0.1,0.2 --goal nan,0,0 -o "$work/out.csv"
expect_error "too many samples" "--dt" "$work/out.csv" -- rollout "$work/skill.json" --start 0.4,0.1,0.2 --dt 0.0001 --duration 3000 -o "$work/out.csv"
expect_error "negative duration" "--duration" "$work/out.csv" -- rollout "$work/skill.json" --start 0.4,0.1,0.2 --duration -1 -o "$work/out.csv"
expect_error "not a skill" "is not a skill" "$work/out.csv" -- rollout "$work/t.json" --start 0.4,0.1,0.2 -o "$work/out.csv"
expect_error "goal orientation on replay" "--goal-orientation: this skill replays" "$work/out.csv" -- rollout "$work/skill.json" --start 0.4,0.1,0.2 --goal-orientation 1,0,0,0 -o "$work/out.csv"
# An existing output is left untouched by a failing command.
echo "keep me" >"$work/existing.json"
expect_error "existing output kept" "line 3, column y" "$work/existing.json" -- learn "$work/malformed.csv" -o "$work/existing.json"
expect_error "track with backwards time" "samples[60].t" "$work/out.json" -- learn "$work/track-bad.json" -o "$work/out.json"
expect_error "track learned with another feature" "orientation_feature" "$work/out.json" -- learn "$work/track.json" --orientation-feature palm -o "$work/out.json"
/usr/bin/python3 -c "
import json,sys
d=json.load(open(sys.argv[1])); d['filter_window']=10; json.dump(d,open(sys.argv[2],'w'))" "$work/track.json" "$work/track-smoothed.json"
expect_error "smoothed track with another window" "filter_window" "$work/out.json" -- learn "$work/track-smoothed.json" --filter-window 5 -o "$work/out.json"
expect_error "rollout --json to stdout" "--json: prints a summary on stdout" "$work/none" -- rollout "$work/skill.json" --start 0.4,0.1,0.2 --json
expect_error "no subcommand" "subcommand" "$work/none" --

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
