/* The header's version macros and the linked library's SunSafePoint_version() against the
 * version CMake read from Cargo.toml (CARGO_VERSION_*).
 * Verifies: SSP-ABI-3
 */
#include <stdio.h>
#include <string.h>

#include "sunsafepoint.h"

#if SUNSAFEPOINT_VERSION != SUNSAFEPOINT_VERSION_MAJOR * 10000 + SUNSAFEPOINT_VERSION_MINOR * 100 + SUNSAFEPOINT_VERSION_PATCH
#error "SUNSAFEPOINT_VERSION is not MAJOR * 10000 + MINOR * 100 + PATCH"
#endif

static int expect(const char *what, long got, long want) {
    if (got == want) {
        return 0;
    }
    fprintf(stderr, "FAIL %s: got %ld, want %ld\n", what, got, want);
    return 1;
}

int main(void) {
    int failures = 0;
    failures += expect("SUNSAFEPOINT_VERSION_MAJOR", SUNSAFEPOINT_VERSION_MAJOR, CARGO_VERSION_MAJOR);
    failures += expect("SUNSAFEPOINT_VERSION_MINOR", SUNSAFEPOINT_VERSION_MINOR, CARGO_VERSION_MINOR);
    failures += expect("SUNSAFEPOINT_VERSION_PATCH", SUNSAFEPOINT_VERSION_PATCH, CARGO_VERSION_PATCH);
    failures += expect("SUNSAFEPOINT_VERSION", SUNSAFEPOINT_VERSION,
                       CARGO_VERSION_MAJOR * 10000L + CARGO_VERSION_MINOR * 100L + CARGO_VERSION_PATCH);
    failures += expect("SunSafePoint_version()", (long)SunSafePoint_version(), SUNSAFEPOINT_VERSION);
    if (strcmp(SUNSAFEPOINT_VERSION_STRING, CARGO_VERSION_STRING) != 0) {
        fprintf(stderr, "FAIL SUNSAFEPOINT_VERSION_STRING: got %s, want %s\n", SUNSAFEPOINT_VERSION_STRING,
                CARGO_VERSION_STRING);
        failures++;
    }
    printf("version %s (%ld): %s\n", SUNSAFEPOINT_VERSION_STRING, (long)SunSafePoint_version(),
           failures == 0 ? "PASSED" : "FAILED");
    return failures == 0 ? 0 : 1;
}
