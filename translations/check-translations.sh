#!/usr/bin/env bash
# The translations are complete: lupdate, run with the build's own lupdate project (the GUI
# and widget sources with their include paths, as `update_translations` runs it) into a copy
# of each translations/*.ts, must find no message without a translation (unfinished: a new
# or changed string) and none the sources no longer have (vanished or obsolete). On failure
# it lists them; `cmake --build BUILD --target update_translations` merges them into the .ts
# files for translating.
#   check-translations.sh LUPDATE LUPDATE_PROJECT_CMAKE GENERATE_SCRIPT SOURCE_DIR
set -euo pipefail
usage="usage: check-translations.sh LUPDATE LUPDATE_PROJECT_CMAKE GENERATE_SCRIPT SOURCE_DIR"
lupdate=${1:?$usage}
project_in=${2:?$usage}
generate=${3:?$usage}
src=${4:?$usage}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake -DIN_FILE="$project_in" -DOUT_FILE="$tmp/project.json" -P "$generate" >"$tmp/generate.log" 2>&1 ||
  { cat "$tmp/generate.log"; echo "FAIL: cannot generate the lupdate project from $project_in"; exit 1; }
status=0
for ts in "$src"/translations/*.ts; do
  copy=$tmp/$(basename "$ts")
  cp "$ts" "$copy"
  "$lupdate" -project "$tmp/project.json" -ts "$copy" >"$tmp/lupdate.log" 2>&1 ||
    { cat "$tmp/lupdate.log"; echo "FAIL: lupdate failed on $(basename "$ts")"; exit 1; }
  messages=$(grep -c "<message" "$copy" || true)
  bad=$(grep -c 'type="unfinished"\|type="vanished"\|type="obsolete"' "$copy" || true)
  if [[ "$bad" != 0 ]]; then
    echo "FAIL: $(basename "$ts"): $bad of $messages messages untranslated or no longer in the sources:"
    awk '/<source>/ {s = $0} /type="(unfinished|vanished|obsolete)"/ {print s}' "$copy" |
      sed -e 's/<\/*source>//g' -e 's/^ */  /' | head -40
    status=1
    continue
  fi
  echo "$(basename "$ts"): all $messages messages translated"
done
exit $status
