#!/usr/bin/env bash
# The whole test suite from a fresh clone: installs dependencies, configures, builds,
# and runs CTest under a virtual X server (GUI tests drive real widgets). .ci/run calls it.
#   packaging/run-tests.sh [extra ctest arguments, e.g. -L io]
set -euo pipefail
cd "$(dirname "$0")/.."
t0=$(date +%s)
packaging/install-deps.sh
t1=$(date +%s)
cmake --preset release
t2=$(date +%s)
cmake --build --preset release
t3=$(date +%s)
rc=0
xvfb-run -a -s "-screen 0 1920x1200x24 +extension GLX" \
  ctest --preset release --no-tests=error "$@" || rc=$?
t4=$(date +%s)
echo "run-tests: install $((t1 - t0)) s, configure $((t2 - t1)) s, build $((t3 - t2)) s, tests $((t4 - t3)) s"
exit $rc
