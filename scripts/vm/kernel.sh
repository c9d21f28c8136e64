#!/usr/bin/env bash
# Obtains the pinned Debian kernel the VM tests boot (docs: tests/vm/README.md) and prints two
# lines: the vmlinuz path, then the modules folder (lib/modules/<version>).
#
# The package is looked for, in order, at $RIGD_VM_KERNEL_DEB, in the cache, and finally fetched
# with `apt-get download` into the cache (no root needed). The cache is
# ${RIGD_VM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/rigd-vm}. Exits 77 (ctest's skip code) with a
# one-line reason when the package cannot be had.
set -euo pipefail

# One pin: a cached .deb stays valid, and module paths are those of this build. Debian's
# linux-image-amd64 pointed here when the harness was written; the PREEMPT_RT flavour
# (6.1.0-58-rt-amd64) has the same module layout and boots the same way.
readonly kernel_version="${RIGD_VM_KERNEL_VERSION:-6.1.0-58-amd64}"
readonly package="linux-image-${kernel_version}"

skip() {
  echo "SKIP: $*" >&2
  exit 77
}

cache="${RIGD_VM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/rigd-vm}"
mkdir -p "$cache" || skip "cannot create the cache folder $cache"
unpacked="$cache/$package"

# Several VM tests start at once under ctest -j: one of them downloads and unpacks, the others
# wait for it.
exec 9>"$cache/.kernel.lock"
flock 9

if [ ! -f "$unpacked/.complete" ]; then
  deb="${RIGD_VM_KERNEL_DEB:-}"
  if [ -n "$deb" ] && [ ! -f "$deb" ]; then
    skip "RIGD_VM_KERNEL_DEB=$deb does not exist"
  fi
  if [ -z "$deb" ]; then
    deb="$(find "$cache" -maxdepth 1 -name "${package}_*_amd64.deb" -print -quit)"
  fi
  if [ -z "$deb" ]; then
    command -v apt-get >/dev/null 2>&1 || skip "no apt-get to download $package"
    echo "kernel.sh: downloading $package into $cache" >&2
    if ! (cd "$cache" && timeout 300 apt-get download -q "$package" >/dev/null 2>"$cache/.apt.err"); then
      skip "apt-get download $package failed: $(tail -n 1 "$cache/.apt.err")"
    fi
    deb="$(find "$cache" -maxdepth 1 -name "${package}_*_amd64.deb" -print -quit)"
    [ -n "$deb" ] || skip "apt-get download $package left no .deb in $cache"
  fi
  rm -rf "$unpacked.tmp"
  dpkg-deb -x "$deb" "$unpacked.tmp" || skip "dpkg-deb -x $deb failed"
  rm -rf "$unpacked"
  mv "$unpacked.tmp" "$unpacked"
  touch "$unpacked/.complete"
fi

vmlinuz="$unpacked/boot/vmlinuz-$kernel_version"
modules="$unpacked/lib/modules/$kernel_version"
[ -f "$vmlinuz" ] || skip "$vmlinuz missing from the unpacked package"
[ -d "$modules/kernel" ] || skip "$modules/kernel missing from the unpacked package"
echo "$vmlinuz"
echo "$modules"
