/* The platform layer for Linux (the x86-64 host, and the static PowerPC and RISC-V programs
 * run by qemu-user): standard output through the C library. No maths from it.
 * Usage: cross_check [CASE [N]] (platform.h).
 * Verifies: SSP-ACC-1, SSP-POL-1 */
#include <stdio.h>

#include "platform.h"

void platform_write(const char *text) { fputs(text, stdout); }

void platform_write_decimal(double x) { printf("%.17g", x); }

int main(int argc, char **argv) {
    int failures = cross_test_main(argc, argv);
    return fflush(stdout) == 0 && failures == 0 ? 0 : 1;
}
