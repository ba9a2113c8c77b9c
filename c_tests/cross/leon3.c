/* The platform layer for the SPARC V8 LEON3 under QEMU (leon3_generic), over the test
 * board's start code (c_tests/boards/leon3/start.c, leon3.ld): output through the APBUART.
 * Linked -nostdlib -ffreestanding: the library archive's compiler builtins provide memcpy
 * and the 64-bit integer routines. */
#include <stddef.h>

#include "apbuart.h"
#include "platform.h"

void platform_write(const char *text) {
    for (; *text; text++) apbuart_put(*text);
}

void platform_write_decimal(double x) { (void)x; }

/* Called by the start code, which prints the status as the run's last line. */
int main(void) { return cross_test_main(0, NULL) == 0 ? 0 : 1; }
