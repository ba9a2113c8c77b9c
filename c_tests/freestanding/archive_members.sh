#!/bin/sh
# archive_members.sh AR NM ARCHIVE HEADER
# The static library holds no member of Rust's hosted runtime: no std, alloc, unwinder,
# panic runtime or backtrace symboliser (addr2line, gimli, object, miniz_oxide,
# rustc_demangle) and no std_detect; only the library's own object and the compiler's
# runtime (compiler_builtins). Every function the header declares is defined in it.
#
# Verifies: SSP-FS-3
set -eu
ar=$1 nm=$2 archive=$3 header=$4

members=$("$ar" t "$archive")
echo "$(echo "$members" | wc -l) members in $archive:"
# Member names are "crate-hash.crate.hash-cgu.N.rcgu.o", or "hash-name.o" for compiler-rt's C.
echo "$members" | sed -E 's/^[0-9a-f]{16}-.*/(compiler-rt objects of compiler_builtins)/; s/^([a-z_0-9]+)[-.].*/\1/' |
    sort | uniq -c
forbidden=$(echo "$members" |
    grep -E '^(std|alloc|core_alloc|unwind|panic_unwind|panic_abort|addr2line|gimli|object|miniz_oxide|adler2?|rustc_demangle|std_detect|hashbrown|memchr|libc|rustc_std_workspace_[a-z]+)[-.]' || true)
if [ -n "$forbidden" ]; then
    echo "FAIL: hosted-runtime members:" >&2
    echo "$forbidden" >&2
    exit 1
fi
echo "$members" | grep -Eq '^sunsafepoint[-.]' || { echo "FAIL: no sunsafepoint object in $archive" >&2; exit 1; }

defined=$("$nm" --defined-only "$archive" 2>/dev/null | awk '$2 == "T" && $3 ~ /^SunSafePoint_/ { print $3 }' | sort -u)
# Declarations start a line: "<type words> [*]SunSafePoint_name(", as c_tests/abi/exports.cmake reads them.
declared=$(grep -Eo '^([A-Za-z_][A-Za-z0-9_]* )+\*?SunSafePoint_[A-Za-z0-9_]*\(' "$header" |
    grep -Eo 'SunSafePoint_[A-Za-z0-9_]*' | sort -u)
[ -n "$declared" ] || { echo "FAIL: no SunSafePoint_* declarations in $header" >&2; exit 1; }
if [ "$defined" != "$declared" ]; then
    echo "FAIL: the archive defines [$(echo $defined)], the header declares [$(echo $declared)]" >&2
    exit 1
fi
echo "defines every declared function: $(echo $declared)"
echo "no std, alloc, unwind, panic runtime or backtrace members"
