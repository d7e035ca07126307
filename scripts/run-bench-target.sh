#!/bin/bash
# run-bench-target.sh TARGET ELF [JSONL] - run a target benchmark ELF under
# QEMU (-icount shift=0, through scripts/run-qemu.sh) and pass its JSON lines
# through to stdout (and to JSONL if given, written only on success).
#
# Fails (non-zero) if QEMU exits non-zero (a failed benchmark, a fault),
# on timeout (RMK_BENCH_TIMEOUT seconds, default 600; status 124), or if the
# run printed no "summary" line. Then the whole QEMU output goes to stderr.
# Everything that is not a JSON line ("== ..." lines of run-qemu.sh) goes to
# stderr too, so stdout is pure JSON Lines.
set -u

if [ $# -lt 2 ] || [ $# -gt 3 ]; then
    echo "usage: $0 TARGET ELF [JSONL]" >&2
    exit 2
fi
target=$1
elf=$2
out=${3:-}
here=$(cd "$(dirname "$0")" && pwd)

log=$(mktemp "${TMPDIR:-/tmp}/rmk-bench.XXXXXX") || exit 2
trap 'rm -f "$log"' EXIT

RMK_QEMU_TIMEOUT=${RMK_BENCH_TIMEOUT:-600} "$here/run-qemu.sh" "$target" "$elf" >"$log" 2>&1
rc=$?

# QEMU's output may end lines with CR LF; keep the JSON lines only.
json=$(tr -d '\r' <"$log" | grep '^{' || true)
if [ "$rc" -eq 0 ] && ! printf '%s\n' "$json" | grep -q '"bench":"summary"'; then
    echo "run-bench-target: $target: no summary line" >&2
    rc=1
fi
if [ "$rc" -ne 0 ]; then
    echo "run-bench-target: $target: FAILED (status $rc); QEMU output:" >&2
    cat "$log" >&2
    exit "$rc"
fi

tr -d '\r' <"$log" | grep -v '^{' >&2
printf '%s\n' "$json"
if [ -n "$out" ]; then
    mkdir -p "$(dirname "$out")"
    printf '%s\n' "$json" >"$out.tmp" && mv "$out.tmp" "$out"
fi
exit 0
