#!/usr/bin/env bash
# Runs every fuzz target (docs/reliability.md), one at a time, for SECONDS_PER_TARGET
# (default 60) each; TARGET... limits the run to those targets. Installs clang-14,
# libFuzzer and llvm-14 when missing (apt-get, as root or with sudo), configures and
# builds the `fuzz` preset, builds the seed corpora (the writers' own output and the
# real files of ../shared/data, or WATERLINE_DATA_DIR), then fuzzes with the corpus
# kept in build/fuzz/corpus/<target> between runs. Every input that crashed, hung or
# ran out of memory is copied to tests/fuzz_regressions/<target>/ (the ordinary test
# suite replays it) and the script exits 1. A summary (executions, exec/s, corpus size,
# findings per target) is written to build/fuzz/summary.txt.
#   fuzz/run-fuzzers.sh 300            # five minutes per target
#   fuzz/run-fuzzers.sh 60 pcd lzf     # one minute each for two targets
set -euo pipefail

seconds=${1:-60}
shift || true
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
data=${WATERLINE_DATA_DIR:-$root/../shared/data}
build=$root/build/fuzz

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
missing=()
command -v clang++-14 >/dev/null || missing+=(clang-14)
ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1 ||
  missing+=(libfuzzer-14-dev)
command -v llvm-symbolizer-14 >/dev/null || missing+=(llvm-14)
if [ ${#missing[@]} -gt 0 ]; then
  echo "run-fuzzers: installing ${missing[*]}"
  as_root apt-get install -y "${missing[@]}"
fi
export ASAN_SYMBOLIZER_PATH=${ASAN_SYMBOLIZER_PATH:-$(command -v llvm-symbolizer-14)}
# Leaks are findings too; a UBSan report stops the run with a stack.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

cmake --preset fuzz >/dev/null
cmake --build "$build" --target fuzzers -j"${JOBS:-2}"

rm -rf "$build/seeds"
if [ -d "$data" ]; then
  "$build/fuzz/fuzz_make_seeds" "$build/seeds" "$data"
else
  echo "run-fuzzers: $data not found: seeds from the writers only"
  "$build/fuzz/fuzz_make_seeds" "$build/seeds"
fi

mapfile -t rows < <("$build/fuzz/fuzz_make_seeds" --list)
if [ $# -gt 0 ]; then
  wanted=" $* "
  selected=()
  for row in "${rows[@]}"; do
    [[ $wanted == *" ${row%% *} "* ]] && selected+=("$row")
  done
  rows=("${selected[@]}")
fi

status=0
summary=$build/summary.txt
printf '%-14s %8s %12s %9s %7s %s\n' target seconds executions exec/s corpus findings >"$summary"
for row in "${rows[@]}"; do
  target=${row%% *}
  max_len=${row##* }
  corpus=$build/corpus/$target
  artifacts=$build/artifacts/$target
  log=$build/logs/$target.log
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  seeds=$build/seeds/$target
  mkdir -p "$seeds"
  dict=()
  [ -f "$root/fuzz/dict/$target.dict" ] && dict=(-dict="$root/fuzz/dict/$target.dict")
  echo "run-fuzzers: fuzz_$target for ${seconds}s (max_len $max_len)"
  before=$(ls "$artifacts" | wc -l)
  t0=$(date +%s)
  # One process (the machine is shared); -timeout: one input taking over 10 s is a hang;
  # -rss_limit_mb / -malloc_limit_mb: more than 2 GB in all or 1 GB at once is a finding.
  set +e
  "$build/fuzz/fuzz_$target" "$corpus" "$seeds" "${dict[@]}" \
    -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$artifacts/" \
    >"$log" 2>&1
  rc=$?
  set -e
  elapsed=$(($(date +%s) - t0))
  found=()
  for f in "$artifacts"/*; do
    [ -f "$f" ] || continue
    name=$(basename "$f")
    dest=$root/tests/fuzz_regressions/$target
    if [ ! -f "$dest/$name" ]; then
      mkdir -p "$dest"
      cp "$f" "$dest/$name"
      found+=("$name")
    fi
  done
  after=$(ls "$artifacts" | wc -l)
  runs=$(awk '/stat::number_of_executed_units:/ {n = $2} END {print n}' "$log")
  rate=$(awk '/stat::average_exec_per_sec:/ {n = $2} END {print n}' "$log")
  size=$(ls "$corpus" | wc -l)
  printf '%-14s %8s %12s %9s %7s %s\n' "$target" "$elapsed" "${runs:-?}" "${rate:-?}" "$size" \
    "${found[*]:-none}" >>"$summary"
  if [ $rc -ne 0 ] || [ "$after" -gt "$before" ]; then
    echo "run-fuzzers: fuzz_$target found a problem (exit $rc), see $log"
    grep -m3 -E 'ERROR|SUMMARY|thrown|runtime error' "$log" || true
    status=1
  fi
done
cat "$summary"
if [ $status -ne 0 ]; then
  echo "run-fuzzers: new inputs are in tests/fuzz_regressions/; fix the reader, then run ctest"
fi
exit $status
