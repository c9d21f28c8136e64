#!/bin/busybox sh
# /init of the VM tests' initramfs (scripts/vm/run.sh builds it; tests/vm/README.md). Loads the
# modules listed in /modules.list in order, mounts the host's / read-only (9p tag hostroot) at
# /host and the results folder (9p tag results) over /host/mnt, binds proc/sys/dev into /host,
# mounts a tmpfs on /dev/shm (a guest's scratch space: a write to 9p is an exit to qemu, far too
# slow for a 1 kHz log; on /dev, the guest's own devtmpfs, it hides nothing of the host's tree,
# where the checkout under test may well live in /tmp) and runs /mnt/.rigd-vm/invocation.sh chrooted there. The last console line it prints is
# "RIGD-VM-RESULT: <rc>"; then it powers the machine off.
/bin/busybox --install -s /bin
export PATH=/bin

result() {
  echo
  echo "RIGD-VM-RESULT: $1"
  sync
  poweroff -f
}

mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev

# Each line: a module file (relative to /modules) and its parameters.
while read -r module params; do
  # shellcheck disable=SC2086  # the parameters are separate words
  insmod "/modules/$module" $params || { echo "rigd-vm: insmod $module $params failed"; result 125; }
done </modules.list

opts=trans=virtio,version=9p2000.L,msize=262144
mkdir -p /host
mount -t 9p -o "$opts,ro" hostroot /host || { echo "rigd-vm: mounting hostroot failed"; result 125; }
mount -t 9p -o "$opts" results /host/mnt || { echo "rigd-vm: mounting results failed"; result 125; }
for fs in proc sys dev; do
  mount --bind "/$fs" "/host/$fs" || { echo "rigd-vm: binding /$fs failed"; result 125; }
done
mkdir -p /host/dev/shm
mount -t tmpfs -o size=256m,mode=1777 scratch /host/dev/shm || {
  echo "rigd-vm: mounting a tmpfs on /dev/shm failed"
  result 125
}

chroot /host /bin/sh /mnt/.rigd-vm/invocation.sh
result $?
