#!/bin/bash
# profile-move.sh [ellipse|piston] [SUBSTEPS]: where the instructions of a
# mover period go on cortex-m4f, exactly. Builds the bench with
# BENCH_MV_PROFILE (one demo, 120 periods; bench/target/bench_move_target.c),
# runs it under QEMU (-icount shift=0) with the translation and execution
# logs on, counts every executed instruction between the bench's markers
# (periods 21 .. 120) and prints the instructions per period by function
# (the stage-level function an instruction was inlined into) and by inline
# chain. The log goes through a pipe (a few hundred MB, never on disk).
# Needs qemu-system-arm, arm-none-eabi-gcc / -addr2line, python3. One run
# at a time (one build directory, build-profile). PROFILE_EXTRA adds
# flags to the bench: PROFILE_EXTRA=-DBENCH_MV_PROFILE_DEADLINE=168000u runs
# under that deadline (instructions a period; SUBSTEPS 0 the defaults);
# PROFILE_EXTRA=-DBENCH_MV_MOTION_STEPS=1000000u
# spreads the motion over 10^6 steps, so the periods are (nearly) at rest.
# PROFILE_WINDOW=FROM:TO counts periods FROM+1 .. TO instead (e.g. 511:512,
# the bench's instr_max_step 512 alone); PROFILE_CALLS=1 adds the calls
# made per period by call site (e.g. who calls phi how often);
# PROFILE_LINES=FN the instructions by source line of FN; PROFILE_STAGE=FN
# the inline chains within the stage-level function FN.
set -euo pipefail
cd "$(dirname "$0")/.."
case "${1:-ellipse}" in
    ellipse) kind=RMK_DEMO_MOVE_ROTATING_ELLIPSE ;;
    piston)  kind=RMK_DEMO_MOVE_PISTON ;;
    *) echo "usage: profile-move.sh [ellipse|piston] [SUBSTEPS]" >&2; exit 2 ;;
esac
sub="${2:-1}"
window=""
periods=100
if [ -n "${PROFILE_WINDOW:-}" ]; then
    from="${PROFILE_WINDOW%%:*}"
    to="${PROFILE_WINDOW##*:}"
    if ! [[ "$from" =~ ^[0-9]+$ && "$to" =~ ^[0-9]+$ ]] || [ "$to" -le "$from" ]; then
        echo "profile-move.sh: PROFILE_WINDOW=FROM:TO with FROM < TO" >&2
        exit 2
    fi
    window="-DBENCH_MV_STEPS=${to}u -DBENCH_MV_PROF_FROM=${from}u"
    periods=$((to - from))
fi
build=build-profile
# the flags are not a make dependency: the bench object is built again
rm -f "$build/cortex-m4f/obj/bench/target/bench_move_target.o"
make -s BUILD="$build" BENCH_TGT_NAMES=move \
    BENCH_EXTRA="-DBENCH_MV_PROFILE -DBENCH_MV_PROFILE_CASE=$kind -DBENCH_MV_PROFILE_SUBSTEPS=${sub}u $window ${PROFILE_EXTRA:-}" \
    "$build/cortex-m4f/bench.elf" >/dev/null
elf="$build/cortex-m4f/bench.elf"
on=$(arm-none-eabi-nm "$elf" | awk '$3 == "bench_mv_prof_on" {print $1}')
off=$(arm-none-eabi-nm "$elf" | awk '$3 == "bench_mv_prof_off" {print $1}')
timeout 1800 qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -monitor none \
    -serial none -semihosting-config enable=on,target=native -icount shift=0 \
    -d in_asm,exec,nochain -D /dev/stderr -kernel "$elf" </dev/null 2>&1 >/dev/null |
    python3 scripts/profile-trace.py "$elf" "$on" "$off" "$periods"
