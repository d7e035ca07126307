#!/usr/bin/env bash
# check-loop-bounds.sh - every loop of the kernel states its bound.
#
#   bash scripts/check-loop-bounds.sh          # kernel/*.[ch] and arena/*.[ch]
#   bash scripts/check-loop-bounds.sh -q       # only the offenders and the total
#   bash scripts/check-loop-bounds.sh FILE...  # these files only
#
# Finds every loop statement (for, while, do) in the code of the files, with
# comments, string and character literals taken out first (so a "for" in a
# comment or a string is no loop, and the "while" closing a do loop is not
# counted twice). A loop passes when a comment containing the word "bound"
# ("bounds", "bounded"; any case; "boundary" does not count) or "at most" is
#   - on one of the lines of its header (from the keyword to the line where
#     its parenthesis closes; for a do loop, the line of the "do"), or
#   - in the comment block directly above it: the up to 4 lines just above
#     the loop that hold only comment text (a blank line or a line of code
#     ends the block).
# The bound itself must be the real one (docs/bounds.md); this script only
# checks that it is written down.
#
# Prints one line per loop ("file:line: ok KIND: the comment line that
# states the bound", or "file:line: MISSING ..."; -q leaves out the passing
# ones), then, one test per loop,
#   loop-bounds: N passed, N failed
# for scripts/check-all.sh. Exit status 1 if a loop has no bound comment,
# 2 on a usage error.
set -u
cd "$(dirname "$0")/.." || exit 2

quiet=0
if [ "${1:-}" = -q ]; then
    quiet=1
    shift
fi
if [ $# -gt 0 ]; then
    files=("$@")
else
    files=(kernel/*.c kernel/*.h arena/*.c arena/*.h)
fi
for f in "${files[@]}"; do
    if [ ! -f "$f" ]; then
        echo "check-loop-bounds: no such file: $f" >&2
        exit 2
    fi
done

awk -v quiet="$quiet" '
# split_line: fills code[FNR] (the line without comments and literals) and
# note[FNR] (the text of the comments on the line). State across lines:
# in_block (inside /* */).
function split_line(s,    i, n, c, c2, cd, cm, q) {
    cd = ""
    cm = ""
    n = length(s)
    i = 1
    while (i <= n) {
        c = substr(s, i, 1)
        c2 = substr(s, i, 2)
        if (in_block) {
            if (c2 == "*/") {
                in_block = 0
                cd = cd " "
                i += 2
            } else {
                cm = cm c
                i++
            }
        } else if (c2 == "/*") {
            in_block = 1
            i += 2
        } else if (c2 == "//") {
            cm = cm substr(s, i + 2)
            i = n + 1
        } else if (c == "\"" || c == "\047") {
            q = c
            cd = cd " "
            i++
            while (i <= n && substr(s, i, 1) != q) {
                if (substr(s, i, 1) == "\\")
                    i++
                i++
            }
            i++
        } else {
            cd = cd c
            i++
        }
    }
    code[FNR] = cd
    note[FNR] = cm
}

function has_bound(t) {
    t = tolower(t)
    return t ~ /(^|[^a-z])bound(s|ed)?([^a-z]|$)/ || index(t, "at most") > 0
}

# Checks the loop whose keyword is on line l of the current file; hdr_end is
# the last line of its header.
function check_loop(l, hdr_end, kind,    k, ok) {
    ok = 0
    for (k = l; !ok && k <= hdr_end; k++)
        if (has_bound(note[k]))
            ok = k
    # The comment block directly above: comment-only lines, at most 4.
    for (k = l - 1; !ok && k >= 1 && k >= l - 4 && is_comment[k]; k--)
        if (has_bound(note[k]))
            ok = k
    if (ok) {
        npass++
        if (!quiet) {
            t = note[ok]
            gsub(/^[ \t*]+|[ \t*]+$/, "", t)
            printf "%s:%d: ok %s: %s\n", fname, l, kind, t
        }
    } else {
        nfail++
        printf "%s:%d: MISSING bound comment (%s loop)\n", fname, l, kind
    }
}

# Scans the code of the current file (all its lines are read) for loops.
function scan_file(    l, rest, kind, depth, j, t, ci, ch, started, hdr_end, tail) {
    for (l = 1; l <= nlines; l++) {
        rest = code[l]
        while (match(rest, /(^|[^A-Za-z0-9_])(for|while|do)([^A-Za-z0-9_]|$)/)) {
            kind = substr(rest, RSTART, RLENGTH)
            gsub(/[^a-z]/, "", kind)
            rest = substr(rest, RSTART + RLENGTH - 1)
            hdr_end = l
            if (kind != "do") {
                # The header ends where the parenthesis after the keyword
                # closes; a "while (...)" followed by ";" is the tail of a
                # do loop, already counted at its "do".
                depth = 0
                started = 0
                tail = ""
                for (j = l; j <= nlines && j <= l + 10; j++) {
                    t = (j == l) ? rest : code[j]
                    for (ci = 1; ci <= length(t); ci++) {
                        ch = substr(t, ci, 1)
                        if (ch == "(") {
                            depth++
                            started = 1
                        } else if (ch == ")") {
                            depth--
                        }
                        if (started && depth == 0)
                            break
                    }
                    if (started && depth == 0) {
                        tail = substr(t, ci + 1)
                        if (tail !~ /[^ \t]/ && j < nlines)
                            tail = code[j + 1]
                        break
                    }
                }
                hdr_end = j
                if (kind == "while" && tail ~ /^[ \t]*;/)
                    continue
            }
            check_loop(l, hdr_end, kind)
        }
    }
}

FNR == 1 {
    if (NR > 1)
        scan_file()
    delete code
    delete note
    delete is_comment
    in_block = 0
    nlines = 0
    fname = FILENAME
}
{
    was_block = in_block
    split_line($0)
    is_comment[FNR] = (code[FNR] !~ /[^ \t]/) && (was_block || $0 ~ /^[ \t]*(\/\*|\/\/)/)
    nlines = FNR
}
END {
    if (NR > 0)
        scan_file()
    printf "loop-bounds: %d passed, %d failed\n", npass, nfail
    exit nfail > 0 ? 1 : 0
}
' "${files[@]}"
