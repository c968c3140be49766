#!/usr/bin/env bash
# The files a desktop and a package manager read, checked by their own validators:
# the AppStream metainfo (appstreamcli, pedantic warnings allowed), the desktop entry
# (desktop-file-validate) and the generated man pages (lexgrog reads their NAME line, man
# renders them without a troff warning).
#   check-packaging-files.sh PACKAGING_SOURCE_DIR MAN_DIR
set -uo pipefail
src=${1:?usage: check-packaging-files.sh PACKAGING_SOURCE_DIR MAN_DIR}
man_dir=${2:?usage: check-packaging-files.sh PACKAGING_SOURCE_DIR MAN_DIR}
fail=0
need() { command -v "$1" >/dev/null || { echo "FAIL: $1 not found (packaging/install-deps.sh installs it)"; fail=1; }; }
need appstreamcli; need desktop-file-validate; need lexgrog; need man
[ $fail = 0 ] || exit 1
appstreamcli validate --no-net --no-color "$src/org.waterline.Waterline.metainfo.xml" || { echo "FAIL: metainfo"; fail=1; }
desktop-file-validate "$src/org.waterline.Waterline.desktop" || { echo "FAIL: desktop entry"; fail=1; }
for page in waterline-cli waterline; do
  f="$man_dir/$page.1.gz"
  if [ ! -s "$f" ]; then echo "FAIL: $f missing"; fail=1; continue; fi
  grep -q "\"$page - " <<<"$(lexgrog "$f")" || { echo "FAIL: $f: no NAME line for $page"; fail=1; }
  warnings=$(zcat "$f" | MANWIDTH=80 man --warnings -l - 2>&1 >/dev/null)
  [ -z "$warnings" ] || { echo "FAIL: $f: $warnings"; fail=1; }
done
# Every sub-command of waterline-cli has its section (read whole: grep -q would cut the pipe).
cli_page=$(zcat "$man_dir/waterline-cli.1.gz" 2>/dev/null)
for sub in calibrate demo evaluate export info mesh project reconstruct report simulate sweep; do
  grep -q "^\.SS $sub\$" <<<"$cli_page" || { echo "FAIL: waterline-cli.1 lacks $sub"; fail=1; }
done
[ $fail = 0 ] && echo "packaging files: metainfo, desktop entry and both man pages valid"
exit $fail
