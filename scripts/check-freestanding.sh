#!/bin/bash
# check-freestanding.sh TARGET NM FLOAT OBJ... - prove that a set of kernel
# objects needs nothing from outside itself.
#
# TARGET  name for the messages (cortex-m3, cortex-m4f, rv32imac, ...)
# NM      the target's nm (arm-none-eabi-nm, riscv64-unknown-elf-nm)
# FLOAT   "soft" (libgcc arithmetic helpers allowed) or "hard" (none allowed)
#
# Every undefined symbol of every object must be one of:
#   1. rmk_*, defined (globally) by another object of the same set, or one of
#      the port hooks rmk_port_cycles / rmk_port_log (provided by port/);
#   2. on soft-float targets only: a libgcc arithmetic helper from the
#      allow-list below (compiler runtime, not a C library).
# Anything else fails, and these fail explicitly, whatever FLOAT says:
#   memcpy memset memmove memcmp strlen and every __aeabi_mem* / __aeabi_memclr*
# (GCC emits them for struct copies or zeroing loops; the kernel must not
# need them).
set -u

if [ $# -lt 4 ]; then
    echo "usage: $0 TARGET NM soft|hard OBJ..." >&2
    exit 2
fi
target=$1 nm=$2 float=$3
shift 3

# Allow-list (extended regex, whole symbol) of libgcc helpers on soft float:
#  - Arm EABI run-time helpers (RTABI): float/double arithmetic, compares,
#    conversions; integer division/modulo and 64-bit shifts/multiply/compare;
#  - generic libgcc names (RISC-V and others): __addsf3 style arithmetic,
#    __eqsf2 style compares, __fix*/__float*/__extend*/__trunc* conversions,
#    __udivdi3 style integer division, 64-bit shifts/multiply, bit counting.
SOFT_ALLOW='__aeabi_(f|d)(add|sub|rsub|mul|div|neg)|__aeabi_c(f|d)(cmpeq|cmple|rcmple)|__aeabi_(f|d)(cmpeq|cmplt|cmple|cmpge|cmpgt|cmpun)|__aeabi_(f2d|d2f|f2iz|f2uiz|d2iz|d2uiz|f2lz|f2ulz|d2lz|d2ulz|i2f|ui2f|l2f|ul2f|i2d|ui2d|l2d|ul2d)|__aeabi_(idiv|uidiv|idivmod|uidivmod|ldivmod|uldivmod|llsl|llsr|lasr|lmul|lcmp|ulcmp)|__(add|sub|mul|div|neg)(sf|df)3|__(neg)(sf|df)2|__(eq|ne|lt|le|gt|ge|un|cmp)(sf|df)2|__(fix|fixuns)(sf|df)(si|di)|__float(un)?(si|di)(sf|df)|__extendsfdf2|__truncdfsf2|__(u)?(div|mod)(si|di)3|__udivmoddi4|__divmoddi4|__(ashl|ashr|lshr)di3|__mul(si|di)3|__(u)?cmpdi2|__(clz|ctz|popcount|parity|ffs)(si|di)2'
FORBID='memcpy|memset|memmove|memcmp|strlen|__aeabi_mem.*'
PORT_HOOKS='rmk_port_cycles|rmk_port_log'

for o in "$@"; do
    if [ ! -f "$o" ]; then
        echo "freestanding: $target: missing object $o" >&2
        exit 2
    fi
done

# Globally defined symbols of the whole set.
defined=$("$nm" -g --defined-only "$@" 2>/dev/null | awk 'NF >= 3 { print $3 }' | sort -u)

bad=0
nundef=0
nhelpers=0
for o in "$@"; do
    for sym in $("$nm" -u "$o" | awk '{ print $NF }'); do
        nundef=$((nundef + 1))
        why=""
        if [[ $sym =~ ^($FORBID)$ ]]; then
            why="forbidden C library call"
        elif [[ $sym == rmk_* ]]; then
            if [[ $sym =~ ^($PORT_HOOKS)$ ]]; then
                :
            elif ! grep -qx -- "$sym" <<<"$defined"; then
                why="rmk_ symbol not defined by any kernel object"
            fi
        elif [[ $sym =~ ^($SOFT_ALLOW)$ ]]; then
            if [ "$float" = soft ]; then
                nhelpers=$((nhelpers + 1))
            else
                why="libgcc helper on a hard-float target"
            fi
        else
            why="not part of the kernel"
        fi
        if [ -n "$why" ]; then
            echo "freestanding: $target: $o: undefined '$sym': $why"
            bad=$((bad + 1))
        fi
    done
done

if [ "$bad" -ne 0 ]; then
    echo "freestanding: $target: FAIL ($bad bad undefined symbol(s))"
    exit 1
fi
helpers=""
[ "$float" = soft ] && helpers=", libgcc helpers: $(for o in "$@"; do "$nm" -u "$o" | awk '{ print $NF }'; done | grep -Ev '^rmk_' | sort -u | tr '\n' ' ')"
echo "freestanding: $target: OK ($# objects, $nundef undefined references, all rmk_/port hooks${helpers% })"
