#!/usr/bin/env bash
# static-analysis.sh - cppcheck (with its MISRA C:2012 addon) and clang-tidy
# over the kernel (kernel/*.c, arena/*.c and the headers they include), in
# both tested configurations, with warnings as errors.
#
#   bash scripts/static-analysis.sh            # everything (2 tools x 2 configs)
#   bash scripts/static-analysis.sh cppcheck   # one tool only (cppcheck|clang-tidy)
#
# A finding fails the run unless it is marked at its place (an inline
# "cppcheck-suppress id" / "NOLINT(check)" comment with the reason), is a
# project-wide MISRA deviation (tools/cppcheck/misra-deviations.txt), or is
# in the baseline of files being rewritten (tools/cppcheck/baseline.txt,
# TODO entries). Rule sets and deviations: docs/static_analysis.md.
#
# Prints a summary per tool and configuration, then one line
#   static-analysis: N passed, N failed
# (one test per tool per configuration) for scripts/check-all.sh.
# Environment: JOBS (parallel jobs, default 2), SA_BUILD (work directory,
# default build/static-analysis).
set -u
cd "$(dirname "$0")/.." || exit 2

JOBS=${JOBS:-2}
OUT=${SA_BUILD:-build/static-analysis}
TOOLS=${1:-all}
case $TOOLS in
all | cppcheck | clang-tidy) ;;
*)
    echo "usage: $0 [all|cppcheck|clang-tidy]" >&2
    exit 2
    ;;
esac
CPPCHECK_DIR=tools/cppcheck
BASELINE=$CPPCHECK_DIR/baseline.txt
DEVIATIONS=$CPPCHECK_DIR/misra-deviations.txt

CONFIGS=(f16 d32)
# shellcheck disable=SC2034 # read through ${!flags_var}
cfg_flags_f16="-DRMK_REAL_DOUBLE=0 -DRMK_INDEX_BITS=16"
# shellcheck disable=SC2034
cfg_flags_d32="-DRMK_REAL_DOUBLE=1 -DRMK_INDEX_BITS=32"
KERNEL_FLAGS="-std=c99 -ffreestanding -Ikernel -Iarena -Iport -Iconfig"

# --------------------------------------------------------------- the tools
# Installs what is missing when run as root (Debian packages cppcheck and
# clang-tidy), else says what to install and fails.
CLANG_TIDY=""
find_clang_tidy() {
    local c
    for c in clang-tidy clang-tidy-14 clang-tidy-15 clang-tidy-16; do
        if command -v "$c" >/dev/null 2>&1; then
            CLANG_TIDY=$c
            return 0
        fi
    done
    return 1
}

missing=()
command -v cppcheck >/dev/null 2>&1 || missing+=(cppcheck)
find_clang_tidy || missing+=(clang-tidy)
if [ ${#missing[@]} -ne 0 ]; then
    if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "static-analysis: installing ${missing[*]} with apt-get"
        DEBIAN_FRONTEND=noninteractive apt-get update -qq &&
            DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
    fi
    missing=()
    command -v cppcheck >/dev/null 2>&1 || missing+=(cppcheck)
    find_clang_tidy || missing+=(clang-tidy)
    if [ ${#missing[@]} -ne 0 ]; then
        echo "static-analysis: missing ${missing[*]}; install with: sudo apt-get install ${missing[*]}"
        echo "static-analysis: 0 passed, 4 failed"
        exit 1
    fi
fi

SOURCES=(kernel/*.c arena/*.c)
mkdir -p "$OUT"
passed=0
failed=0
summary=()

# Baseline entries "id:file" without comments.
baseline_entries() {
    sed -e 's/#.*//' -e 's/[[:space:]]*$//' "$BASELINE" | grep -v '^$' || true
}

# ----------------------------------------------------------------- cppcheck
# One run per configuration, -j JOBS, a fresh build directory (the
# whole-program checks and the MISRA cross-file rules need it).
run_cppcheck() {
    local cfg=$1 flags_var="cfg_flags_$1"
    local dir="$OUT/cppcheck-$cfg" log="$OUT/cppcheck-$cfg.txt"
    local start=$SECONDS rc n nbase
    rm -rf "$dir"
    mkdir -p "$dir"
    # shellcheck disable=SC2086
    cppcheck --enable=warning,style,performance,portability --std=c99 \
        --inline-suppr --error-exitcode=1 --quiet \
        --addon="$CPPCHECK_DIR/misra.json" \
        --suppressions-list="$DEVIATIONS" --suppressions-list="$BASELINE" \
        --cppcheck-build-dir="$dir" -j "$JOBS" \
        ${!flags_var} -Ikernel -Iarena -Iport -Iconfig \
        --template='{file}:{line}:{column}: {severity}: {message} [{id}]' \
        "${SOURCES[@]}" >"$log" 2>&1
    rc=$?
    n=$(grep -cE '^[^ ]+:[0-9]+:[0-9]+: ' "$log")
    nbase=$(baseline_entries | grep -vc '^clang-tidy-' || true)
    echo "== cppcheck $cfg ($((SECONDS - start))s): $n finding(s); baseline entries: $nbase"
    if [ "$rc" -ne 0 ] || [ "$n" -ne 0 ]; then
        sed 's/^/    /' "$log"
        failed=$((failed + 1))
        summary+=("cppcheck-$cfg FAILED ($n)")
    else
        passed=$((passed + 1))
        summary+=("cppcheck-$cfg ok")
    fi
}

# --------------------------------------------------------------- clang-tidy
# Each source file once (JOBS at a time); the kernel headers' findings are
# reported through --header-filter and counted once. Baseline entries for
# clang-tidy read "clang-tidy-CHECK:FILE".
run_clang_tidy() {
    local cfg=$1 flags_var="cfg_flags_$1"
    local dir="$OUT/clang-tidy-$cfg" log="$OUT/clang-tidy-$cfg.txt"
    local start=$SECONDS n nbase nbad rc=0
    rm -rf "$dir"
    mkdir -p "$dir"
    export CLANG_TIDY dir KERNEL_FLAGS
    export SA_CFG_FLAGS=${!flags_var}
    # shellcheck disable=SC2016
    printf '%s\n' "${SOURCES[@]}" | xargs -P "$JOBS" -I{} sh -c '
        f=$1; o="$dir/$(echo "$f" | tr / _).txt"
        "$CLANG_TIDY" --quiet --warnings-as-errors="*" \
            --header-filter="^(kernel|arena)/" "$f" -- $KERNEL_FLAGS $SA_CFG_FLAGS >"$o" 2>&1
        echo "$?" >"$o.rc"' sh {}
    for f in "$dir"/*.rc; do
        [ "$(cat "$f")" -eq 0 ] || rc=1
    done
    # Diagnostics "file:line:col: warning|error: text [check,...]", paths
    # relative to the repository, each once.
    cat "$dir"/*.txt |
        grep -E '^[^ ]+:[0-9]+:[0-9]+: (warning|error): ' |
        sed -e "s|^$PWD/||" -e 's/,-warnings-as-errors\]$/]/' | sort -u >"$log.all"
    # Split off the baseline: a finding of check C in file F is baselined
    # if the baseline has "clang-tidy-C:F".
    baseline_entries | sed -n 's/^clang-tidy-//p' >"$dir/baseline"
    awk 'FILENAME == ARGV[1] { base[$0] = 1; next }
         {
             file = $0; sub(/:.*/, "", file)
             check = $0; sub(/.*\[/, "", check); sub(/\]$/, "", check)
             if ((check ":" file) in base) print > "/dev/stderr"; else print
         }' "$dir/baseline" "$log.all" >"$log" 2>"$log.baselined"
    n=$(wc -l <"$log")
    nbad=$(wc -l <"$log.baselined")
    nbase=$(wc -l <"$dir/baseline")
    echo "== clang-tidy $cfg ($((SECONDS - start))s): $n finding(s), $nbad baselined ($nbase baseline entries)"
    # A non-zero exit with every finding baselined is fine; one without any
    # finding at all (a crash, a compile error without a diagnostic line)
    # is not.
    if [ "$rc" -ne 0 ] && [ "$n" -eq 0 ] && [ "$nbad" -eq 0 ]; then
        echo "    clang-tidy failed without a diagnostic:"
        cat "$dir"/*.txt | tail -n 20 | sed 's/^/    /'
        n=1
    fi
    if [ "$n" -ne 0 ]; then
        sed 's/^/    /' "$log"
        failed=$((failed + 1))
        summary+=("clang-tidy-$cfg FAILED ($n)")
    else
        passed=$((passed + 1))
        summary+=("clang-tidy-$cfg ok")
    fi
}

echo "static-analysis: $(cppcheck --version), $("$CLANG_TIDY" --version | grep -m1 -o 'version [0-9.]*'), jobs $JOBS"
for cfg in "${CONFIGS[@]}"; do
    case $TOOLS in all | cppcheck) run_cppcheck "$cfg" ;; esac
    case $TOOLS in all | clang-tidy) run_clang_tidy "$cfg" ;; esac
done
echo
printf '  %s\n' "${summary[@]}"
echo "static-analysis: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
