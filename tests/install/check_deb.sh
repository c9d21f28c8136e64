#!/usr/bin/env bash
# ctest install.deb: CPack builds the .deb from BUILD_DIR; its control file depends on Debian's
# runtime libraries (dpkg-shlibdeps), lists /etc/rigd as conffiles and carries the maintainer
# scripts, and its payload has the binaries, the unit and the rig file at the paths the unit
# names.
#   check_deb.sh BUILD_DIR
set -euo pipefail
build="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}
command -v dpkg-shlibdeps >/dev/null || { echo "SKIP: no dpkg-shlibdeps (Debian package dpkg-dev)"; exit 77; }

cpack --config "$build/CPackConfig.cmake" -G DEB -B "$out" >"$out/cpack.log" 2>&1 ||
  { cat "$out/cpack.log"; fail "cpack -G DEB"; }
deb="$(find "$out" -maxdepth 1 -name 'rigd_*.deb' | head -n 1)"
[ -n "$deb" ] || fail "no rigd_*.deb in $out"
echo "ok: $(basename "$deb") ($(stat -c %s "$deb") bytes)"

depends="$(dpkg-deb -f "$deb" Depends)"
echo "Depends: $depends"
for lib in libyaml-cpp libspdlog libsystemd libstdc++6; do
  case "$depends" in *"$lib"*) ;; *) fail "Depends lacks $lib" ;; esac
done
echo "ok: Depends lists Debian's runtime libraries"

dpkg-deb -e "$deb" "$out/control"
for f in conffiles postinst prerm postrm; do
  [ -f "$out/control/$f" ] || fail "control file $f missing"
done
grep -q '/rigd/rigd.yaml$' "$out/control/conffiles" || fail "rigd.yaml is not a conffile"
echo "ok: conffiles and maintainer scripts"

dpkg-deb -x "$deb" "$out/root"
unit="$(find "$out/root" -path '*/systemd/system/rigd.service' | head -n 1)"
[ -n "$unit" ] || fail "no rigd.service in the package"
for word in $(sed -n 's/^Exec\(Start\|StopPost\)=//p' "$unit"); do
  case "$word" in
    /*) [ -e "$out/root$word" ] || fail "the unit names $word, which the package lacks" ;;
  esac
done
echo "ok: the package holds every path its unit names"
