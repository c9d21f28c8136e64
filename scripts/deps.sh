#!/usr/bin/env bash
# Installs rigd's build and test dependencies from Debian 12's packages (clang with its libFuzzer
# and sanitizer runtimes for scripts/fuzz.sh; comedilib for hal/comedi; qemu, busybox and the
# tools the VM tests put in their guest, scripts/vm; libmatio for MAT telemetry; matplotlib for
# rigd plot; jsonschema for checking the shipped YAML against config/rigd.schema.json;
# systemd-analyze for the unit's tests; dpkg-dev for CPack's .deb). Works as root and, for other
# users, through sudo.
# Skips apt-get entirely when everything is already installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libsystemd-dev rt-tests
  clang libclang-rt-14-dev
  libcomedi-dev libcomedi0
  qemu-system-x86 busybox-static cpio kmod iproute2 can-utils python3
  libmatio-dev python3-matplotlib python3-yaml python3-jsonschema
  systemd dpkg-dev file
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  sudo=()
elif command -v sudo >/dev/null 2>&1; then
  sudo=(sudo)
else
  echo "deps.sh: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi
echo "deps.sh: installing ${missing[*]}" >&2
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
