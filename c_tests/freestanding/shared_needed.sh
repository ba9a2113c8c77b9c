#!/bin/sh
# shared_needed.sh READELF LIBRARY
# The shared library depends on no other library but, at most, the C library: no
# libgcc_s (unwinder), libpthread, libdl, libm or librt.
#
# Verifies: SSP-FS-4
set -eu
readelf=$1 library=$2
needed=$("$readelf" -dW "$library" | sed -nE 's/.*\(NEEDED\).*\[(.*)\]/\1/p')
echo "NEEDED entries of $library: ${needed:-none}"
extra=$(echo "$needed" | grep -Ev '^(libc\.so\.[0-9]+)?$' || true)
if [ -n "$extra" ]; then
    echo "FAIL: needs more than the C library:" >&2
    echo "$extra" >&2
    exit 1
fi
