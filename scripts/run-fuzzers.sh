#!/usr/bin/env bash
# Runs every libFuzzer target in BUILD/fuzz for SECONDS each, starting from fuzz/corpus/<name>/.
# A crash, leak or hang fails the script; the crashing input is left in build/fuzz/artifacts/.
# The fuzzers are single-threaded: FUZZ_JOBS (default: the core count) of them run at once.
set -euo pipefail
build=${1:-build/asan}
seconds=${2:-5}
jobs=${FUZZ_JOBS:-$(nproc)}
root=$(cd "$(dirname "$0")/.." && pwd)
artifacts="$build/artifacts"
mkdir -p "$artifacts"
shopt -s nullglob
rm -f "$artifacts"/*.status

# One fuzzer: its log in artifacts/<name>.log, its status in artifacts/<name>.status.
run_one() {
  local fuzzer=$1 name corpus
  name=$(basename "$fuzzer")
  corpus="$build/corpus/$name"
  mkdir -p "$corpus"
  local seeds=("$root/fuzz/corpus/$name")
  [ -d "${seeds[0]}" ] || seeds=()
  echo "fuzz: $name for ${seconds}s"
  local status=0
  "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$artifacts/$name-" -print_final_stats=0 "$corpus" "${seeds[@]}" \
    >"$artifacts/$name.log" 2>&1 || status=$?
  echo "$status" >"$artifacts/$name.status"
}

fuzzers=()
for fuzzer in "$build"/fuzz/fuzz_*; do
  [ -x "$fuzzer" ] && fuzzers+=("$fuzzer")
done
running=0
for fuzzer in "${fuzzers[@]}"; do
  run_one "$fuzzer" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait

failed=0
for fuzzer in "${fuzzers[@]}"; do
  name=$(basename "$fuzzer")
  if [ "$(cat "$artifacts/$name.status" 2>/dev/null || echo 1)" != 0 ]; then
    tail -40 "$artifacts/$name.log"
    echo "fuzz: $name FAILED (log: $artifacts/$name.log)" >&2
    failed=1
  fi
done
[ "$failed" = 0 ] || exit 1
echo "fuzz: ${#fuzzers[@]} fuzzers ran clean"
