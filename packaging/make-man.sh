#!/usr/bin/env bash
# Writes the man pages of both executables from their own --help (help2man), so a page
# never says what the program does not: waterline-cli.1 with every sub-command's help as a
# section, waterline.1 with the GUI's options. Run by the build (packaging/CMakeLists.txt):
#   packaging/make-man.sh BIN_DIR OUT_DIR VERSION
# Output: OUT_DIR/waterline-cli.1.gz and OUT_DIR/waterline.1.gz (gzip -n: reproducible).
set -euo pipefail
bin=${1:?usage: make-man.sh BIN_DIR OUT_DIR VERSION}
out=${2:?usage: make-man.sh BIN_DIR OUT_DIR VERSION}
version=${3:?usage: make-man.sh BIN_DIR OUT_DIR VERSION}
command -v help2man >/dev/null || { echo "make-man: help2man not found (packaging/install-deps.sh installs it)" >&2; exit 1; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The programs are called by name, so their usage lines say "waterline-cli", not a build path.
export PATH="$bin:$PATH" QT_QPA_PLATFORM=offscreen LC_ALL=C.UTF-8

# troff-safe verbatim text: backslashes escaped, lines starting with . or ' protected.
verbatim() { sed -e 's/\\/\\e/g' -e "s/^\([.']\)/\\\\\&\1/"; }

subcommands=$(waterline-cli --help | awk '/^Subcommands:/ {on = 1; next} on && NF {print $1}')
[ -n "$subcommands" ] || { echo "make-man: waterline-cli --help lists no sub-command" >&2; exit 1; }
{
  echo "[SUB-COMMANDS]"
  echo "Each sub-command has its own options; \\fBwaterline-cli\\fR \\fIsub-command\\fR \\fB--help\\fR prints them."
  for c in $subcommands; do
    echo ".SS $c"
    echo ".nf"
    waterline-cli "$c" --help | verbatim
    echo ".fi"
  done
  echo "[EXIT STATUS]"
  echo "0 success; 2 bad usage (an impossible parameter value names the parameter and its"
  echo "range); 3 bad input data (the message names the file, the record or byte offset, and"
  echo "what is wrong); 4 failed or cancelled, and for \\fBreconstruct\\fR also a track lost for"
  echo "more than the allowed share of the mission. The contract, /usr/share/doc/waterline/contract.md,"
  echo "has each sub-command's own codes."
  echo "[SEE ALSO]"
  echo ".BR waterline (1)."
  echo "The command-line guide, /usr/share/doc/waterline/cli.md, and the file formats,"
  echo "/usr/share/doc/waterline/formats.md."
} >"$work/cli.h2m"

{
  echo "[DESCRIPTION]"
  echo "The inspection workbench: opens a mission, a scan folder or a reconstruction result,"
  echo "reconstructs in the background and shows scans, maps, occupancy grids and meshes in"
  echo "3-D views."
  echo "[SEE ALSO]"
  echo ".BR waterline-cli (1)."
  echo "The user guide, /usr/share/doc/waterline/user-guide.md."
} >"$work/gui.h2m"

help2man --no-info --no-discard-stderr --version-string="$version" --section=1 \
  --name="rebuild partially submerged marine structures from LiDAR and sonar" \
  --include="$work/cli.h2m" --output="$work/waterline-cli.1" waterline-cli
help2man --no-info --no-discard-stderr --version-string="$version" --section=1 \
  --name="inspection workbench for partially submerged marine structures" \
  --include="$work/gui.h2m" --output="$work/waterline.1" waterline
for page in waterline-cli.1 waterline.1; do
  grep -q '^\.SH' "$work/$page" || { echo "make-man: $page has no section" >&2; exit 1; }
  gzip -9n -c "$work/$page" >"$out/$page.gz.tmp"
  mv "$out/$page.gz.tmp" "$out/$page.gz"
done
