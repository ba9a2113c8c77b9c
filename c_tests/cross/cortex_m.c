/* The platform layer for the Cortex-M targets under QEMU (mps2-an386, Cortex-M4F;
 * mps2-an500, Cortex-M7; mps2-an505, Cortex-M33), over the bare-metal example's start code
 * (examples/bare-metal/startup.c: the vector table, a reset handler that enables the FPU
 * before any floating point, output and exit through ARM semihosting, and a fault handler
 * that reports any fault, such as the library's panic handler's trap, and ends the run with a
 * failure). Linked with the board's link script (examples/bare-metal/link.ld;
 * c_tests/boards/mps2/an505.ld on the AN505), -nostdlib: the library archive's own
 * compiler builtins provide memcpy and the soft-float routines. */
#include "platform.h"

void console_write(const char *text); /* examples/bare-metal/startup.c */

void platform_write(const char *text) { console_write(text); }

void platform_write_decimal(double x) { (void)x; }

/* Called by the start code, which exits QEMU with success if it returns 0. */
int main(void) { return cross_test_main(-1); }
