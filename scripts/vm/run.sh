#!/usr/bin/env bash
# Runs GUEST_SCRIPT inside a qemu VM booting Debian's kernel with real comedi, CAN and 9p modules
# (tests/vm/README.md has the whole picture).
#
#   scripts/vm/run.sh GUEST_SCRIPT RESULTS_DIR [TIMEOUT_S] [ARG...]
#
# The guest sees the host's / read-only and RESULTS_DIR writable at /mnt; GUEST_SCRIPT runs there
# as root under /bin/sh, from the caller's working directory, with ARGs, RIG_VM_GUEST=1,
# RIGD_VM_RESULTS=/mnt and the caller's RIG_* and GTEST_* variables. Its console output lands in
# RESULTS_DIR/console.log. Exit status: the guest script's; 77 (skip) with a reason when qemu,
# busybox or the kernel cannot be had; 124 with the console's tail when the VM timed out (default
# 240 s); 125 when the guest could not set itself up.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"

skip() {
  echo "SKIP: $*" >&2
  exit 77
}
die() {
  echo "run.sh: $*" >&2
  exit 2
}

[ $# -ge 2 ] || die "usage: run.sh GUEST_SCRIPT RESULTS_DIR [TIMEOUT_S] [ARG...]"
script="$(realpath "$1")"
results="$2"
timeout_s="${3:-240}"
shift $(($# < 3 ? $# : 3))
[ -f "$script" ] || die "no guest script $1"
case "$script$PWD" in
  *[[:space:]]*) die "the guest script's path and the working directory must not contain spaces" ;;
esac
[ -d /mnt ] || die "the host has no /mnt, where the guest mounts the results folder"

qemu="$(command -v qemu-system-x86_64 || true)"
[ -n "$qemu" ] || skip "qemu-system-x86_64 not installed (Debian package qemu-system-x86)"
busybox="$(command -v busybox || true)"
[ -n "$busybox" ] || skip "busybox not installed (Debian package busybox-static)"
if ldd "$busybox" >/dev/null 2>&1; then
  skip "$busybox is dynamically linked; the initramfs needs busybox-static"
fi
for tool in cpio modinfo timeout; do
  command -v "$tool" >/dev/null 2>&1 || skip "$tool not installed"
done

rc=0
kernel_paths="$("$here/kernel.sh")" || rc=$?
[ "$rc" -eq 0 ] || exit "$rc"
vmlinuz="$(sed -n 1p <<<"$kernel_paths")"
modules="$(sed -n 2p <<<"$kernel_paths")"

# The modules the tests need, with their parameters; dependencies are resolved below. comedi
# keeps 4 legacy minors for comedi_config, so comedi_test configures itself on /dev/comedi4.
wanted=(
  "virtio_pci" "9pnet_virtio" "9p"
  "comedi comedi_num_legacy_minors=4" "comedi_test"
  "can" "can_raw" "can_dev" "vcan"
)

declare -A module_file=() module_params=() loaded=()
while IFS= read -r f; do
  name="${f##*/}"
  name="${name%.ko}"
  module_file["${name//-/_}"]="${f#"$modules/"}"
done < <(find "$modules/kernel" -name '*.ko')

order=()
# Depth-first: a module is listed after everything it depends on.
add_module() {
  local name="${1//-/_}" dep
  [ -z "${loaded[$name]:-}" ] || return 0
  [ -n "${module_file[$name]:-}" ] || die "module $name not in $modules"
  loaded[$name]=1
  for dep in $(modinfo -F depends "$modules/${module_file[$name]}" | tr ',' ' '); do
    add_module "$dep"
  done
  order+=("$name")
}
for entry in "${wanted[@]}"; do
  read -r name params <<<"$entry"
  module_params["${name//-/_}"]="${params:-}"
  add_module "$name"
done

cache="${RIGD_VM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/rigd-vm}"
list=""
for name in "${order[@]}"; do
  list+="${module_file[$name]} ${module_params[$name]:-}"$'\n'
done
# The initramfs is cached under the hash of what goes into it.
hash="$( (cat "$here/init.sh" "$busybox"; echo "$modules"; printf '%s' "$list") | sha256sum | cut -c1-16)"
initrd="$cache/initrd-$hash.cpio.gz"
if [ ! -f "$initrd" ]; then
  staging="$(mktemp -d "$cache/initrd.XXXXXX")"
  mkdir -p "$staging"/{bin,proc,sys,dev,host,modules}
  cp "$busybox" "$staging/bin/busybox"
  cp "$here/init.sh" "$staging/init"
  chmod 755 "$staging/init"
  printf '%s' "$list" >"$staging/modules.list"
  for name in "${order[@]}"; do
    mkdir -p "$staging/modules/$(dirname "${module_file[$name]}")"
    cp "$modules/${module_file[$name]}" "$staging/modules/${module_file[$name]}"
  done
  (cd "$staging" && find . | cpio -o -H newc --quiet | gzip -1) >"$initrd.tmp.$$"
  mv "$initrd.tmp.$$" "$initrd"
  rm -rf "$staging"
fi

# What the guest runs: cd, environment and the script with its arguments, quoted for /bin/sh.
quote() { printf "'%s'" "${1//\'/\'\\\'\'}"; }
mkdir -p "$results/.rigd-vm"
results="$(realpath "$results")"
rm -f "$results/console.log"
{
  echo "cd $(quote "$PWD") || exit 125"
  echo "export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME=/mnt TMPDIR=/mnt/.rigd-vm LANG=C.UTF-8"
  echo "export RIG_VM_GUEST=1 RIGD_VM_RESULTS=/mnt"
  while IFS= read -r var; do
    echo "export $var=$(quote "${!var}")"
  done < <(compgen -v | grep -E '^(RIG_|GTEST_)' || true)
  printf 'exec /bin/sh %s' "$(quote "$script")"
  for arg in "$@"; do printf ' %s' "$(quote "$arg")"; done
  echo
} >"$results/.rigd-vm/invocation.sh"

# The console's last lines without carriage returns and SeaBIOS's terminal escapes.
console_tail() { tail -n 40 "$results/console.log" | tr -d '\r' | sed 's/\x1b\[[0-9;?]*[a-zA-Z]//g' >&2; }

started=$(date +%s.%N)
qemu_rc=0
timeout --kill-after=10 "$timeout_s" "$qemu" -accel tcg -m 1024 -smp 1 -nographic -no-reboot \
  -nic none -kernel "$vmlinuz" -initrd "$initrd" \
  -append 'console=ttyS0 panic=-1 quiet' \
  -virtfs local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap \
  -virtfs "local,path=$results,mount_tag=results,security_model=none" \
  </dev/null >"$results/console.log" 2>&1 || qemu_rc=$?
elapsed=$(awk -v a="$started" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')

line="$(tr -d '\r' <"$results/console.log" | grep -E '^RIGD-VM-RESULT: [0-9]+$' | tail -n 1 || true)"
if [ -z "$line" ]; then
  if [ "$qemu_rc" -eq 124 ] || [ "$qemu_rc" -eq 137 ]; then
    echo "run.sh: the VM timed out after ${timeout_s} s; console tail ($results/console.log):" >&2
    rc=124
  else
    echo "run.sh: the VM ended (qemu status $qemu_rc) without a result line; console tail:" >&2
    rc=125
  fi
  console_tail
  exit "$rc"
fi
rc="${line#RIGD-VM-RESULT: }"
echo "run.sh: guest finished with status $rc in ${elapsed} s (console: $results/console.log)" >&2
if [ "$rc" -ne 0 ]; then
  console_tail
fi
exit "$rc"
