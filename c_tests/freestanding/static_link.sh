#!/bin/sh
# static_link.sh CC SOURCE ARCHIVE INCLUDE_DIR WORK_DIR
# A fully static link of an ordinary C program, `cc -static app.c libsunsafepoint.a -lm`
# (the program uses libm itself), succeeds without any warning (glibc warns when a static
# program pulls in getaddrinfo, getpwuid_r, dlopen, ... as Rust's std did) and runs.
#
# Verifies: SSP-FS-5
set -eu
cc=$1 source=$2 archive=$3 include=$4 work=$5
mkdir -p "$work"
exe="$work/static_app" log="$work/static_link.log"
echo "$cc -static -I$include $source $archive -lm"
if ! "$cc" -static -std=c99 -Wall -Wextra -Wpedantic -Werror -I"$include" "$source" "$archive" -lm -o "$exe" > "$log" 2>&1; then
    cat "$log" >&2
    echo "FAIL: the static link failed" >&2
    exit 1
fi
if [ -s "$log" ]; then
    cat "$log" >&2
    echo "FAIL: the static link printed warnings" >&2
    exit 1
fi
"$exe" nav
echo "linked without warnings and ran"
