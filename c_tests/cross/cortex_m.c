/* The platform layer for the Cortex-M targets under QEMU (mps2-an386, Cortex-M4F;
 * mps2-an500, Cortex-M7; mps2-an505, Cortex-M33), over the bare-metal example's start code
 * (examples/bare-metal/startup.c: the vector table, a reset handler that enables the FPU
 * before any floating point, output and exit through ARM semihosting, and a fault handler
 * that reports any fault, such as the library's panic handler's trap, and ends the run with a
 * failure). Linked with the board's link script (examples/bare-metal/link.ld;
 * c_tests/boards/mps2/an505.ld on the AN505), -nostdlib: the library archive's own
 * compiler builtins provide memcpy and the soft-float routines. The command line comes by
 * semihosting too (c_tests/boards/mps2/qemu.sh passes it). */
#include <stdint.h>

#include "../boards/command_line.h"
#include "platform.h"

void console_write(const char *text); /* examples/bare-metal/startup.c */

void platform_write(const char *text) { console_write(text); }

void platform_write_decimal(double x) { (void)x; }

/* Called by the start code, which exits QEMU with success if it returns 0. */
int main(void) {
    static char line[128];
    static char *argv[4];
    uintptr_t block[2] = {(uintptr_t)line, sizeof line - 1};
    register uintptr_t r0 __asm__("r0") = 0x15; /* SYS_GET_CMDLINE */
    register uintptr_t r1 __asm__("r1") = (uintptr_t)block;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return cross_test_main(r0 == 0 ? split_command_line(line, argv, 3) : 0, argv);
}
