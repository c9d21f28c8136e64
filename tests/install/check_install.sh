#!/usr/bin/env bash
# ctest install.tree: `cmake --install` of BUILD_DIR into a staging DESTDIR holds everything the
# systemd unit references (ExecStart's and ExecStopPost's binary and rig file, the user in
# sysusers.d), the rig file validates where it was installed, and the unit passes
# `systemd-analyze verify` and scores under the exposure threshold of `systemd-analyze security`.
# verify needs the unit's executables to exist, so it runs on a copy whose paths point into the
# staging tree; the installed unit itself is what security scores.
#   check_install.sh BUILD_DIR
set -euo pipefail
build="$1"
stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}

DESTDIR="$stage" cmake --install "$build" >/dev/null
unit="$(find "$stage" -path '*/systemd/system/rigd.service' | head -n 1)"
[ -n "$unit" ] || fail "no rigd.service under the staged tree"
echo "ok: unit ${unit#"$stage"}"

# Every absolute path the unit's command lines name must be in the tree.
for key in ExecStart ExecStopPost; do
  line="$(sed -n "s/^$key=//p" "$unit")"
  [ -n "$line" ] || fail "$key missing"
  for word in $line; do
    case "$word" in
      /*) [ -e "$stage$word" ] || fail "$key names $word, which was not installed" ;;
    esac
  done
  echo "ok: $key=$line"
done
binary="$(sed -n 's/^ExecStart=\([^ ]*\).*/\1/p' "$unit")"
config="$(sed -n 's/^ExecStart=.*--config \([^ ]*\).*/\1/p' "$unit")"
[ -x "$stage$binary" ] || fail "$binary is not executable"
"$stage$binary" check-config "$stage$config" >/dev/null || fail "the installed $config does not validate"
echo "ok: the installed rig file validates"

user="$(sed -n 's/^User=//p' "$unit")"
sysusers="$(find "$stage" -path '*/sysusers.d/rigd.conf' | head -n 1)"
[ -n "$sysusers" ] || fail "no sysusers.d/rigd.conf"
grep -q "^u $user " "$sysusers" || fail "sysusers.d/rigd.conf does not create User=$user"
for g in $(sed -n 's/^SupplementaryGroups=//p' "$unit"); do
  grep -q "^g $g " "$sysusers" || fail "sysusers.d/rigd.conf does not create group $g"
done
echo "ok: sysusers.d creates $user and the unit's groups"
for f in rigctl rigd-sim-drive; do
  [ -x "$stage$(dirname "$binary")/$f" ] || fail "$f not installed next to rigd"
done
[ -n "$(find "$stage" -path '*/udev/rules.d/60-rigd.rules')" ] || fail "no udev rule"
echo "ok: rigctl, rigd-sim-drive and the udev rule installed"

if ! command -v systemd-analyze >/dev/null; then
  echo "SKIP: no systemd-analyze (Debian package systemd)"
  exit 77
fi
prefix="$(dirname "$(dirname "$binary")")"
mkdir -p "$stage/verify"
sed "s|$prefix/|$stage$prefix/|g" "$unit" >"$stage/verify/rigd.service"
systemd-analyze verify "$stage/verify/rigd.service" || fail "systemd-analyze verify"
echo "ok: systemd-analyze verify"
score="$(systemd-analyze security --offline=yes "$unit" 2>/dev/null | sed -n 's/.*Overall exposure level for rigd.service: \([0-9.]*\).*/\1/p')"
[ -n "$score" ] || fail "systemd-analyze security gave no score"
echo "systemd-analyze security: exposure $score (0 = locked down, 10 = unprotected)"
awk -v s="$score" 'BEGIN { exit !(s <= 2.5) }' || fail "exposure $score above 2.5"
echo "ok: exposure $score <= 2.5"
