#!/usr/bin/env bash
# cppcheck with its MISRA C:2012 addon over the header, the Simulink glue and the C test
# programs. Fails on any finding not listed in misra-deviations.txt; a listed deviation that
# matches no finding is noted, not failed.
#
# Usage: tests/static_analysis/cppcheck.sh
#
# No cppcheck release is asked for: the deviations are written to hold for the releases
# Debian ships (bookworm's 2.10, trixie's 2.17), because
# - each names a MISRA rule (misra-c2012-<rule>, the addon's id in every release) or a core
#   check by its id, and a file or a folder glob, never a line number, so code that moves,
#   or a release that reports a finding on another line, still matches;
# - a release may report fewer findings than another (a check made more precise), so an
#   unmatched deviation is only noted, for the list to be pruned where no release needs it;
# - the information messages of later releases that are no findings about the code
#   (checkersReport, the list of active checkers, since 2.13; normalCheckLevelMaxBranches,
#   the branch limit of the normal check level, since 2.14) are suppressed on the command
#   line; 2.10, which has no such ids, reports those as unmatched suppressions of no file,
#   which are not noted.
# A release that finds what 2.10 does not fails, as it should: fix the code or list the
# deviation (with its reason in docs/verification.md).
# (No --cppcheck-build-dir: files it skips as unchanged would leave their deviations
# unmatched.)
set -euo pipefail
cd "$(dirname "$0")/../.."

# The deliverable C: the header, and the Simulink glue that goes into a model. Then the
# test programs. Not analysed: benches/c (a baseline that transcribes Basilisk's own
# module, kept in Basilisk's shape so that the comparison is fair; not built by the tests),
# the test support that the memo checks include (tests/support/c, see the deviations list),
# c_tests/support (its check against libm), and the QEMU boards' start code and runtime
# (c_tests/boards) with the cross check (c_tests/cross), which are no deliverable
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
# cross-file phase do not set cppcheck's exit code, and an unmatched suppression sets it, so
# the exit code tells only whether cppcheck ran, and the findings printed are counted.
findings="$(mktemp)"
trap 'rm -f "$findings"' EXIT
analyse() {
    local status=0
    cppcheck --quiet --std=c99 --platform=unix64 \
        --enable=warning,style,performance,portability,information \
        --addon=misra --suppressions-list=tests/static_analysis/misra-deviations.txt \
        --suppress=missingIncludeSystem --suppress=checkersReport --suppress=normalCheckLevelMaxBranches \
        -I include -I examples/simulink -I c_tests/memo -I c_tests/abi \
        --template='{file}:{line}:{column}: {severity}: {id}: {message}' "$@" 2> "$findings" || status=$?
    # Unmatched deviations of the list (those of the command line name no file).
    grep ': unmatchedSuppression: ' "$findings" | grep -v '^nofile:' | sed 's/^/note: /' || true
    if [ "$status" -ne 0 ] || grep -qv ': unmatchedSuppression: ' "$findings"; then
        grep -v ': unmatchedSuppression: ' "$findings" >&2 || true
        echo "cppcheck: findings not listed in tests/static_analysis/misra-deviations.txt" \
             "(exit status $status)" >&2
        exit 1
    fi
}

cppcheck --version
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
