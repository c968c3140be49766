#!/usr/bin/env bash
# Builds a sanitizer preset and runs its tests under it (docs/reliability.md "Sanitizers").
#   packaging/run-sanitizers.sh asan [--out FILE.json] [extra ctest arguments]
#   packaging/run-sanitizers.sh tsan [--out FILE.json] [extra ctest arguments]
# asan: the dev-asan preset (Debug, AddressSanitizer + UndefinedBehaviorSanitizer, leaks
#       checked), every test of the suite.
# tsan: the dev-tsan preset (ThreadSanitizer), the tests of the parallel parts only.
# A sanitizer report fails its test: UBSan halts on the first error, ASan and TSan exit
# non-zero. Leaks and races inside system libraries (Mesa, fontconfig, TBB's scheduler)
# are suppressed by tests/sanitize/*.supp, which name those libraries only.
# Environment: JOBS (build and ctest jobs, default 2), NICE (build niceness, default 10),
# TARGETS (space-separated build targets instead of the default: everything for asan, the
# tests below for tsan; pass the matching ctest -R to run only those).
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-}
shift || true
out=""
if [[ ${1:-} == --out ]]; then
  out=$2
  shift 2
fi
jobs=${JOBS:-2}
niceness=${NICE:-10}
supp=$PWD/tests/sanitize

# The parallel parts: the simulator, registration's attitude search (in the tracking
# tests), occupancy fusion, ball pivoting's blocks and the mesh stage's cancellation.
tsan_tests=(test_sim_mission test_sim_sea test_mapping test_occupancy_fusion
            test_surface_ball_pivoting test_surface_mesh_cancel test_pipeline_mesh_cancel
            test_phased_progress)

case $kind in
  asan)
    preset=dev-asan
    targets=(all)
    ctest_select=()
    export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    run=()
    ;;
  tsan)
    preset=dev-tsan
    targets=("${tsan_tests[@]}")
    regex="^($(IFS='|'; echo "${tsan_tests[*]}"))\$"
    ctest_select=(-R "$regex")
    export TSAN_OPTIONS="suppressions=$supp/tsan.supp:second_deadlock_stack=1:history_size=4"
    # TSan's shadow memory needs the fixed layout that address randomisation can break.
    run=(setarch "$(uname -m)" -R)
    ;;
  *)
    echo "usage: $0 asan|tsan [--out FILE.json] [ctest arguments]" >&2
    exit 2
    ;;
esac

t0=$(date +%s)
commit=$(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo "+changes")
cmake --preset "$preset" -DWATERLINE_BUILD_BENCH=OFF >/dev/null
if [[ -n ${TARGETS:-} ]]; then
  read -r -a targets <<<"$TARGETS"
fi
nice -n "$niceness" cmake --build "build/$preset" -j "$jobs" --target "${targets[@]}"
t1=$(date +%s)
log="build/$preset/sanitizer-ctest.log"
set +e
"${run[@]}" xvfb-run -a -s "-screen 0 1920x1200x24 +extension GLX" \
  nice -n "$niceness" ctest --test-dir "build/$preset" -j "$jobs" --no-tests=error \
  --output-on-failure "${ctest_select[@]}" "$@" 2>&1 | tee "$log"
rc=$?
set -e
t2=$(date +%s)

summary=$(grep -E '^[0-9]+% tests passed' "$log" | tail -1 || true)
total=$(sed -nE 's/.* out of ([0-9]+)$/\1/p' <<<"$summary")
failed=$(sed -nE 's/.*, ([0-9]+) tests? failed.*/\1/p' <<<"$summary")
last="build/$preset/Testing/Temporary/LastTest.log"
count() { grep -c "$1" "$last" 2>/dev/null || true; }
asan_reports=$(count 'ERROR: AddressSanitizer')
leak_reports=$(count 'ERROR: LeakSanitizer')
ubsan_reports=$(count 'runtime error:')
tsan_reports=$(count 'WARNING: ThreadSanitizer')
failed_names=$(sed -nE 's/^[[:space:]]*[0-9]+ - ([A-Za-z0-9_]+) .*/\1/p' "$log" | paste -sd, -)
echo "run-sanitizers $kind: build $((t1 - t0)) s, tests $((t2 - t1)) s, $summary"
echo "  reports: ASan $asan_reports, LSan $leak_reports, UBSan $ubsan_reports, TSan $tsan_reports"

if [[ -n $out ]]; then
  mkdir -p "$(dirname "$out")"
  cat >"$out" <<EOF
{
  "what": "packaging/run-sanitizers.sh $kind",
  "preset": "$preset",
  "date_utc": "$(date -u +%Y-%m-%dT%H:%M:%SZ)",
  "commit": "$commit",
  "compiler": "$(c++ --version | head -1)",
  "jobs": $jobs,
  "targets": "${targets[*]}",
  "ctest_arguments": "${ctest_select[*]} $*",
  "load_average_after": "$(cut -d' ' -f1-3 /proc/loadavg)",
  "build_s": $((t1 - t0)),
  "tests_s": $((t2 - t1)),
  "tests_run": ${total:-0},
  "tests_failed": ${failed:-0},
  "failed_tests": "$failed_names",
  "reports": {"asan": $asan_reports, "lsan": $leak_reports, "ubsan": $ubsan_reports,
              "tsan": $tsan_reports}
}
EOF
  echo "  written $out"
fi
exit "$rc"
