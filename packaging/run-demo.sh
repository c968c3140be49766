#!/usr/bin/env bash
# The main job from a fresh clone: installs dependencies, builds, then opens the GUI on
# the built-in demo mission where a display exists, or runs the headless pipeline and
# prints where its outputs went.
set -euo pipefail
cd "$(dirname "$0")/.."
packaging/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
bin=build/release/bin
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" && -x $bin/waterline ]]; then
  exec "$bin/waterline" --demo "$@"
fi
exec "$bin/waterline-cli" demo "$@"
