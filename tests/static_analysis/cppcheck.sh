#!/usr/bin/env bash
# cppcheck with its MISRA C:2012 addon over the header, the Simulink glue and the C test
# programs. Fails on any finding not listed in misra-deviations.txt, and on any listed
# deviation that no longer matches a finding (so the list stays exact).
#
# Usage: tests/static_analysis/cppcheck.sh
# (No --cppcheck-build-dir: files it skips as unchanged would leave their deviations
# unmatched.)
set -euo pipefail
cd "$(dirname "$0")/../.."

# The deliverable C: the header, and the Simulink glue that goes into a model. Then the
# test programs. Not analysed: benches/c (a baseline that transcribes Basilisk's own
# module, kept in Basilisk's shape so that the comparison is fair; not built by the tests)
# and c_tests/abi/cxx_program.cpp (C++, outside MISRA C). c_tests/abi/layout_basilisk.c is
# analysed on its own: it includes Basilisk's payload headers, whose typedefs carry our
# header's names on purpose (the layout comparison), which would otherwise show as
# cross-file name clashes (rules 5.6, 5.7) between two programs that are never linked;
# so is c_tests/abi/basilisk_headers.c, once for each include order it is built with.
sources=(include/sunsafepoint.h examples/simulink/*.c c_tests/memo/*.c c_tests/consumers/*.c c_tests/freestanding/*.c)
for source in c_tests/abi/*.c; do
    case "$source" in
        c_tests/abi/layout_basilisk.c | c_tests/abi/basilisk_headers.c) ;;
        *) sources+=("$source") ;;
    esac
done

# It reads Basilisk's payload headers from bsk-sdk (in .venv, which .ci/test-all.sh sets
# up); findings inside those third-party headers are not ours.
python="${PYTHON:-.venv/bin/python}"
bsk_payloads="$("$python" -c 'import bsk_sdk, os; print(os.path.dirname(bsk_sdk.__file__))')/include/Basilisk/architecture/msgPayloadDefC"
[ -f "$bsk_payloads/NavAttMsgPayload.h" ] || { echo "no bsk-sdk payload headers at $bsk_payloads" >&2; exit 1; }

# Every finding left after the deviations fails the check. Findings of the addon's
# cross-file phase do not set cppcheck's exit code, so the findings printed are counted too.
findings="$(mktemp)"
trap 'rm -f "$findings"' EXIT
analyse() {
    local status=0
    cppcheck --quiet --error-exitcode=1 --std=c99 --platform=unix64 \
        --enable=warning,style,performance,portability,information \
        --addon=misra --suppressions-list=tests/static_analysis/misra-deviations.txt \
        --suppress=missingIncludeSystem -I include -I examples/simulink -I c_tests/memo -I c_tests/abi \
        --template='{file}:{line}:{column}: {severity}: {id}: {message}' "$@" 2> "$findings" || status=$?
    if [ "$status" -ne 0 ] || [ -s "$findings" ]; then
        cat "$findings" >&2
        echo "cppcheck: findings not listed in tests/static_analysis/misra-deviations.txt," \
             "or deviations listed there that match no finding (exit status $status)" >&2
        exit 1
    fi
}

# The deviations list what cppcheck 2.10 (Debian 12's) reports; another release finds
# other things, so the list would not match.
version="$(cppcheck --version)"
case "$version" in
    "Cppcheck 2.10"*) echo "$version" ;;
    *) echo "tests/static_analysis/cppcheck.sh: the deviations are for Cppcheck 2.10, not $version" >&2; exit 1 ;;
esac
# An unmatched deviation (information: unmatchedSuppression) fails the first run.
analyse "${sources[@]}"
# layout.h's anonymous enum constant serves only as an array size, which the addon may read
# as an unused tag (rule 2.4, listed for layout.h; see docs/verification.md).
analyse --suppress=unmatchedSuppression --suppress="*:$bsk_payloads/*" \
    -I "$bsk_payloads" c_tests/abi/layout_basilisk.c
for basilisk_first in 0 1; do
    analyse --suppress=unmatchedSuppression --suppress="*:$bsk_payloads/*" \
        -I "$bsk_payloads/../.." -DBASILISK_FIRST=$basilisk_first c_tests/abi/basilisk_headers.c
done
echo "cppcheck: no finding outside the listed MISRA deviations ($(( ${#sources[@]} + 2 )) files)"
