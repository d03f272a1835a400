#!/usr/bin/env bash
# Runs one libFuzzer harness for SECONDS from its seed corpora, with new inputs kept in a scratch
# folder (or in $FUZZ_CORPUS, kept between runs); fails on any crash, leak, timeout (a slow
# input: 10 s) or out-of-memory (2 GB).
#   run_fuzzer.sh FUZZER SECONDS SEED_DIR...
set -euo pipefail
fuzzer=$1 seconds=$2
shift 2
seeds=()
for d in "$@"; do [[ -d $d ]] && seeds+=("$d"); done
# A crashing input is kept beside the build as <harness>-crash-<sha1> (libFuzzer prints the path).
artifacts="$PWD/$(basename "$fuzzer")-"
if [[ -n ${FUZZ_CORPUS:-} ]]; then
  work=$FUZZ_CORPUS
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$artifacts" "$work" "${seeds[@]}"
