#!/usr/bin/env bash
# Runs the README's two set-up commands, exactly as written, on a fresh Debian 12 root made
# with debootstrap, inside a chroot. Needs root and Debian's package archive.
#   scripts/check-fresh-machine.sh [ROOT_DIR]      (default /var/tmp/cartwheel-deb12)
# The clone of this repository and a copy of ../shared go into ROOT_DIR/work/.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
root=${1:-/var/tmp/cartwheel-deb12}
mirror=${DEBIAN_MIRROR:-http://deb.debian.org/debian}

command -v debootstrap >/dev/null || apt-get install -y debootstrap
if [ ! -x "$root/bin/bash" ]; then
  echo "== debootstrap bookworm into $root"
  debootstrap --variant=minbase bookworm "$root" "$mirror"
fi
cleanup() { for m in dev/pts dev proc sys; do umount "$root/$m" 2>/dev/null || true; done; }
trap cleanup EXIT
mount --bind /dev "$root/dev"; mount --bind /dev/pts "$root/dev/pts"
mount -t proc proc "$root/proc"; mount -t sysfs sys "$root/sys"
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true

echo "== fresh clone of $repo (committed state) into $root/work/main"
rm -rf "$root/work"; mkdir -p "$root/work"
git clone -q "$repo" "$root/work/main"
cp -r "$repo/../shared" "$root/work/shared"

# The README's commands, extracted so the check uses exactly what the README says.
mapfile -t commands < <(sed -n '/<!-- setup-commands -->/,/<!-- \/setup-commands -->/p' \
                          "$repo/README.md" | grep -E '^\s*\./')
[ ${#commands[@]} -eq 2 ] || { echo "expected 2 set-up commands in README.md" >&2; exit 1; }
for c in "${commands[@]}"; do
  echo "== chroot: $c"
  chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb \
    bash -c "cd /work/main && $c"
done
echo "== both README commands succeeded on a fresh Debian 12 root"
