#!/bin/bash
# run-qemu.sh TARGET ELF [LOG] - run a bare-metal test ELF under QEMU.
#
# TARGET: cortex-m3 | cortex-m4f | cortex-m7 | rv32imac
# The program prints through semihosting and ends with SYS_EXIT_EXTENDED,
# so QEMU's exit status is the test's status, and so is ours. A run that
# does not finish within RMK_QEMU_TIMEOUT seconds (default 300) fails with
# status 124 and a TIMEOUT message. With LOG, the output also goes there.
set -u

if [ $# -lt 2 ] || [ $# -gt 3 ]; then
    echo "usage: $0 TARGET ELF [LOG]" >&2
    exit 2
fi
target=$1
elf=$2
log=${3:-}
timeout_s=${RMK_QEMU_TIMEOUT:-300}

case "$target" in
    cortex-m3)  qemu=(qemu-system-arm -M mps2-an385 -cpu cortex-m3) ;;
    cortex-m4f) qemu=(qemu-system-arm -M mps2-an386 -cpu cortex-m4) ;;
    cortex-m7)  qemu=(qemu-system-arm -M mps2-an500 -cpu cortex-m7) ;;
    rv32imac)   qemu=(qemu-system-riscv32 -M virt -bios none) ;;
    *) echo "run-qemu: unknown target '$target'" >&2; exit 2 ;;
esac

if [ ! -f "$elf" ]; then
    echo "run-qemu: $target: no such ELF: $elf" >&2
    exit 2
fi
if ! command -v "${qemu[0]}" >/dev/null 2>&1; then
    echo "run-qemu: $target: ${qemu[0]} not found (run scripts/ensure-tools.sh)" >&2
    exit 2
fi

run() {
    echo "== $target: ${qemu[*]} -kernel $elf"
    # stdin from /dev/null: QEMU must not wait on or grab the terminal.
    # --kill-after: a QEMU that ignores SIGTERM is killed 5 s later.
    timeout --kill-after=5 "$timeout_s" "${qemu[@]}" \
        -nographic -monitor none -serial none \
        -semihosting-config enable=on,target=native \
        -icount shift=0 \
        -kernel "$elf" </dev/null 2>&1
    rc=$?
    if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
        echo "== $target: TIMEOUT: no exit after ${timeout_s} s (hang?) - FAIL"
        rc=124
    elif [ "$rc" -eq 0 ]; then
        echo "== $target: exit status 0 - PASS"
    else
        echo "== $target: exit status $rc - FAIL"
    fi
    return "$rc"
}

if [ -n "$log" ]; then
    mkdir -p "$(dirname "$log")"
    run | tee "$log"
    exit "${PIPESTATUS[0]}"
else
    run
    exit $?
fi
