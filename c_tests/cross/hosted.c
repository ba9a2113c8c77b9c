/* The platform layer for Linux (the x86-64 host, and the static PowerPC and RISC-V programs
 * run by qemu-user): standard output through the C library. No maths from it.
 * Usage: cross_check [CASE]   dumps case CASE's inputs and outputs as well.
 * Verifies: SSP-ACC-1, SSP-POL-1 */
#include <stdio.h>
#include <stdlib.h>

#include "platform.h"

void platform_write(const char *text) { fputs(text, stdout); }

void platform_write_decimal(double x) { printf("%.17g", x); }

int main(int argc, char **argv) {
    long verbose_case = argc > 1 ? strtol(argv[1], NULL, 10) : -1;
    int failures = cross_test_main(verbose_case);
    return fflush(stdout) == 0 && failures == 0 ? 0 : 1;
}
