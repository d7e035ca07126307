#!/usr/bin/env bash
# valgrind-tests.sh BIN... - the host tests under valgrind memcheck (quick
# mode: the same tests, fewer random iterations). Any invalid access, use of
# uninitialised memory or leak fails the run.
set -u
if ! command -v valgrind >/dev/null; then
    if [ "$(id -u)" = 0 ]; then
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq valgrind
    fi
    command -v valgrind >/dev/null || { echo "valgrind is missing: apt-get install valgrind"; echo "0 passed, 1 failed"; exit 1; }
fi
rc=0
pass=0
fail=0
for b in "$@"; do
    echo "== valgrind $b --quick"
    out=$(RMK_TEST_UNDER_VALGRIND=1 valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect "$b" --quick 2>&1) || rc=1
    echo "$out" | grep -vE '^[0-9]+ passed, [0-9]+ failed$'
    line=$(echo "$out" | grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -n 1)
    p=${line%% passed*}
    f=${line#*passed, }
    f=${f%% failed*}
    pass=$((pass + ${p:-0}))
    fail=$((fail + ${f:-1}))
done
echo "valgrind: $pass passed, $fail failed"
[ $rc -eq 0 ] && [ $fail -eq 0 ]
