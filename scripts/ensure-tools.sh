#!/bin/sh
# ensure-tools.sh - make sure the cross compilers and QEMU used by the
# bare-metal targets are installed. Quiet and quick when they all are.
# If one is missing and we are root (or sudo exists), runs `apt-get update`
# once and installs the Debian packages; if still missing, says what to
# install and exits 1.
set -u

# tool:Debian package
TOOLS="qemu-system-arm:qemu-system-arm
qemu-system-riscv32:qemu-system-misc
arm-none-eabi-gcc:gcc-arm-none-eabi
riscv64-unknown-elf-gcc:gcc-riscv64-unknown-elf"

missing_pkgs() {
    for entry in $TOOLS; do
        tool=${entry%%:*}
        pkg=${entry#*:}
        command -v "$tool" >/dev/null 2>&1 || printf '%s\n' "$pkg"
    done
}

pkgs=$(missing_pkgs)
[ -z "$pkgs" ] && exit 0

pkgs=$(printf '%s\n' "$pkgs" | sort -u | tr '\n' ' ')
echo "ensure-tools: missing packages: $pkgs" >&2

if [ "$(id -u)" -eq 0 ]; then
    SUDO=""
elif command -v sudo >/dev/null 2>&1; then
    SUDO="sudo"
else
    SUDO="none"
fi

if [ "$SUDO" != "none" ] && command -v apt-get >/dev/null 2>&1; then
    echo "ensure-tools: apt-get update && apt-get install -y $pkgs" >&2
    # shellcheck disable=SC2086
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq >&2 &&
        $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $pkgs >&2
fi

still=$(missing_pkgs)
if [ -n "$still" ]; then
    echo "ensure-tools: still missing, please install (Debian/Ubuntu):" >&2
    echo "  apt-get install $(printf '%s\n' "$still" | sort -u | tr '\n' ' ')" >&2
    for entry in $TOOLS; do
        tool=${entry%%:*}
        command -v "$tool" >/dev/null 2>&1 || echo "  (no '$tool' in PATH)" >&2
    done
    exit 1
fi
echo "ensure-tools: all tools installed" >&2
exit 0
