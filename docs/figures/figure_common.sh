# figure_common.sh: what make_figures.sh and make_combined_figures.sh share, sourced by
# both after they set `name` (the script's name in messages) and before their own steps:
# the usage text, the binaries of BUILD_DIR, WORK_DIR / OUT_DIR / WINDOW, the private
# settings folder, the timed step lines and the screenshot of the GUI's 3-D view.
# Sets: build cli gui here work out window result start; defines step and shoot.

if [[ $# -lt 1 || $# -gt 2 || "$1" == -h || "$1" == --help ]]; then
  sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'
  exit 2
fi
build=$(cd "$1" && pwd)
cli=$build/bin/waterline-cli
gui=$build/bin/waterline
for b in "$cli" "$gui"; do
  [[ -x $b ]] || { echo "$name: $b not found; build the targets waterline and waterline-cli" >&2; exit 2; }
done
here=$(cd "$(dirname "$0")" && pwd)
work=${WORK_DIR:-$build/$default_work}
out=${OUT_DIR:-$here}
window=${WINDOW:-$default_window}
mkdir -p "$work" "$out"
work=$(cd "$work" && pwd)
result=$work/result
# A private settings folder: no saved window layout changes the pictures.
export XDG_CONFIG_HOME=$work/config

start=$(date +%s)
step() { printf '[%s %4ds] %s\n' "$name" "$(( $(date +%s) - start ))" "$*"; }

shoot() {  # shoot PNG GUI_ARGS...: one screenshot of the 3-D view of the result folder
  local png=$1
  shift
  local cmd=("$gui" "$result" --frame occupancy --window-size "$window"
             --screenshot-viewport --screenshot "$out/$png" "$@")
  if [[ ${NO_XVFB:-0} == 1 ]]; then
    "${cmd[@]}"
  else
    xvfb-run -a -s "-screen 0 1920x1200x24 +extension GLX" "${cmd[@]}"
  fi
  local bytes
  bytes=$(stat -c %s "$out/$png")
  step "wrote $out/$png ($(( bytes / 1024 )) KiB)"
  if (( bytes > 400 * 1024 )); then echo "$name: $png is over 400 KiB; try a smaller WINDOW" >&2; fi
}
