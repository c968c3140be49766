#!/usr/bin/env bash
# Proves the .deb installs and runs on a clean Debian 12: builds it with CPack, makes a
# brand-new minimal Debian 12 root (debootstrap --variant=minbase), installs the package
# there with `apt-get install ./waterline_*.deb` (apt resolves the declared dependencies and
# nothing else), then runs `waterline-cli --version`, `waterline-cli demo` and
# `waterline --demo --screenshot` under Xvfb inside it.
#
#   packaging/check-deb-install.sh [BUILD_DIR] [--out RESULT.json]
#
# BUILD_DIR: a configured and built tree (default build/release). Needs root (debootstrap,
# chroot, mount) and the network (Debian's mirror). Prints the figures (package size,
# dependencies, install and run times) and writes them as JSON with --out. Exit 0 only when
# every step passed.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/release
out=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) out=${2:?--out needs a file}; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) build=$1; shift ;;
  esac
done
[[ "$(id -u)" == 0 ]] || { echo "check-deb-install: needs root (debootstrap, chroot, mount)" >&2; exit 2; }
[[ -f "$build/CPackConfig.cmake" ]] || { echo "check-deb-install: $build is not a configured build (no CPackConfig.cmake)" >&2; exit 2; }
export DEBIAN_FRONTEND=noninteractive
command -v debootstrap >/dev/null || apt-get install -y -q debootstrap >/dev/null
command -v dpkg-shlibdeps >/dev/null || apt-get install -y -q dpkg-dev >/dev/null

elapsed() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

work=$(mktemp -d "${TMPDIR:-/tmp}/wl-deb-check.XXXX")
root=$work/root
cleanup() {
  for m in dev/pts dev proc sys; do umount -l "$root/$m" 2>/dev/null || true; done
  rm -rf --one-file-system "$work"
}
trap cleanup EXIT

echo "check-deb-install: building the package"
cmake --build "$build" >/dev/null
t0=$(date +%s.%N)
cpack --config "$build/CPackConfig.cmake" -B "$work/pkg" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; echo "check-deb-install: cpack failed" >&2; exit 1; }
pack_s=$(elapsed "$t0")
deb=$(ls "$work"/pkg/waterline_*.deb)
deb_size=$(stat -c %s "$deb")
depends=$(dpkg-deb -f "$deb" Depends)
installed_kb=$(dpkg-deb -f "$deb" Installed-Size)
echo "check-deb-install: $(basename "$deb"), $deb_size bytes, installed $installed_kb KiB"
echo "  Depends: $depends"

echo "check-deb-install: a minimal Debian 12 root (debootstrap, about a minute)"
t0=$(date +%s.%N)
debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian >"$work/debootstrap.log" 2>&1 ||
  { tail -20 "$work/debootstrap.log"; echo "check-deb-install: debootstrap failed" >&2; exit 1; }
root_s=$(elapsed "$t0")
cp /etc/resolv.conf "$root/etc/resolv.conf"
mount -t proc proc "$root/proc"; mount -t sysfs sys "$root/sys"
mount --bind /dev "$root/dev"; mount --bind /dev/pts "$root/dev/pts"
cp "$deb" "$root/tmp/"
in_root() { chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
  DEBIAN_FRONTEND=noninteractive /bin/bash -c "$1"; }

echo "check-deb-install: apt-get install ./$(basename "$deb")"
t0=$(date +%s.%N)
in_root "apt-get update -q >/dev/null && apt-get install -y -q /tmp/$(basename "$deb")" >"$work/install.log" 2>&1 ||
  { tail -30 "$work/install.log"; echo "check-deb-install: the package did not install" >&2; exit 1; }
install_s=$(elapsed "$t0")
packages_pulled=$(grep -oP '\d+(?= newly installed)' "$work/install.log" || echo 0)
# Xvfb only for this check (a desktop has its own X server), not a dependency of the package.
in_root "apt-get install -y -q --no-install-recommends xvfb xauth >/dev/null" >"$work/xvfb.log" 2>&1 ||
  { tail -20 "$work/xvfb.log"; echo "check-deb-install: cannot install Xvfb in the root" >&2; exit 1; }

step() {  # name command: runs it in the root, prints its time, fails the check on error
  local t0
  t0=$(date +%s.%N)
  if ! in_root "$2" >"$work/$1.log" 2>&1; then
    tail -30 "$work/$1.log"; echo "check-deb-install: '$2' failed in the fresh root" >&2; exit 1
  fi
  elapsed "$t0"
}
version_s=$(step version "waterline-cli --version")
version=$(cat "$work/version.log")
demo_s=$(step demo "cd /tmp && waterline-cli demo --out /tmp/demo")
screenshot_s=$(step screenshot "cd /tmp && xvfb-run -a -s '-screen 0 1280x800x24 +extension GLX' waterline --demo --screenshot /tmp/shot.png --window-size 1280x800")
shot_bytes=$(stat -c %s "$root/tmp/shot.png" 2>/dev/null || echo 0)
[[ "$shot_bytes" -gt 10000 ]] || { echo "check-deb-install: the screenshot is missing or empty ($shot_bytes bytes)" >&2; exit 1; }
for f in usr/share/applications/org.waterline.Waterline.desktop usr/share/metainfo/org.waterline.Waterline.metainfo.xml \
         usr/share/man/man1/waterline-cli.1.gz usr/share/man/man1/waterline.1.gz usr/share/doc/waterline/copyright; do
  [[ -s "$root/$f" ]] || { echo "check-deb-install: /$f not installed" >&2; exit 1; }
done

summary=$(cat <<JSON
{
  "benchmark": "deb_install",
  "format": 1,
  "date": "$(date -u +%Y-%m-%dT%H:%M:%SZ)",
  "package": "$(basename "$deb")",
  "deb_bytes": $deb_size,
  "installed_kib": $installed_kb,
  "depends": "$depends",
  "packages_pulled_in": $packages_pulled,
  "version_output": "$version",
  "times_s": {"cpack": $pack_s, "debootstrap": $root_s, "apt_install": $install_s,
              "cli_version": $version_s, "cli_demo": $demo_s, "gui_screenshot": $screenshot_s},
  "screenshot_bytes": $shot_bytes,
  "machine": {"cores": $(nproc), "load_avg": "$(cut -d' ' -f1-3 /proc/loadavg)"}
}
JSON
)
echo "$summary"
if [[ -n "$out" ]]; then
  mkdir -p "$(dirname "$out")"
  echo "$summary" >"$out.tmp" && mv "$out.tmp" "$out"
fi
echo "check-deb-install: passed"
