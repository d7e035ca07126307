#!/usr/bin/env bash
# compare-bits.sh REF_LOG LOG... - the "bits NAME 0x..." lines that tests
# print (rmk_test_bits) must be the same in every log as in REF_LOG: the
# same real type gives the same bits on the host and on every target.
set -u
ref=$1
shift
want=$(grep -E '^bits ' "$ref" | sort)
if [ -z "$want" ]; then
    echo "compare-bits: no 'bits' lines in $ref"
    echo "0 passed, 1 failed"
    exit 1
fi
n=$(wc -l <<<"$want")
pass=0
fail=0
for log in "$@"; do
    got=$(grep -E '^bits ' "$log" | sort)
    if [ "$got" = "$want" ]; then
        echo "same bits: $log ($n hashes) = $ref"
        pass=$((pass + 1))
    else
        echo "DIFFERENT bits: $log vs $ref"
        diff <(echo "$want") <(echo "$got") | sed 's/^/    /'
        fail=$((fail + 1))
    fi
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
