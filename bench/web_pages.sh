#!/usr/bin/env bash
# The web face's page load times with 100 versions in the library: each page opened in a fresh
# headless Chromium tab (Debian's chromium, playwright-core from the test tools), from navigation
# start to the view drawn (its data fetched), median and max of 5 after one warm-up.
# Target: every page under 1 s on this machine (docs/web.md).
# Usage: bench/web_pages.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
tools=${MIMIC_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/mimic}/test-tools
scripts/fetch_test_tools >/dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
node tests/web/browser_test.mjs --bench --mimicd "$build/server/mimicd" --mimic "$build/client/mimic" \
  --tools "$tools" --csv examples/pick-and-place.csv --out "$out"
