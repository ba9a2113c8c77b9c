/* Start code and platform layer for the SPARC V8 LEON3 under QEMU (leon3_generic): RAM at
 * 0x40000000, the APBUART for output. The start code enables the FPU (PSR.EF), marks the
 * register window above the start one invalid (WIM), sets the stack and calls cross_start.
 * Traps stay disabled (PSR.ET = 0): a trap, such as a register-window overflow deeper than
 * six calls, puts the processor in error mode, which QEMU reports and stops on; the run
 * then fails for want of its last line. At the end `ta 0` with traps disabled makes QEMU's
 * LEON3 shut down. Linked with leon3.ld, -nostdlib -ffreestanding: the library archive's
 * compiler builtins provide memcpy and the 64-bit integer routines. */
#include <stdint.h>

#include "platform.h"

#define APBUART_DATA (*(volatile uint32_t *)0x80000100u)
#define APBUART_STATUS (*(volatile uint32_t *)0x80000104u)
#define APBUART_TRANSMITTER_READY 0x4u

void platform_write(const char *text) {
    for (; *text; text++) {
        while (!(APBUART_STATUS & APBUART_TRANSMITTER_READY)) {
        }
        APBUART_DATA = (uint32_t)(unsigned char)*text;
    }
}

void platform_write_decimal(double x) { (void)x; }

extern uint32_t __bss_start[], __bss_end[];

void __attribute__((noreturn, used)) cross_start(void) {
    uint32_t *d;
    for (d = __bss_start; d < __bss_end; d++) *d = 0;
    (void)cross_test_main(-1);
    __asm__ volatile("ta 0");
    for (;;) {
    }
}

__asm__(".section .text.start,\"ax\",@progbits\n"
        ".global _start\n"
        "_start:\n"
        "  rd %psr, %g1\n"
        "  set 0x1000, %g2\n" /* PSR.EF: the FPU on */
        "  or %g1, %g2, %g1\n"
        "  wr %g1, %psr\n"
        "  nop\n  nop\n  nop\n"
        "  and %g1, 0x1f, %g2\n" /* WIM = 1 << ((CWP + 1) mod 8) */
        "  add %g2, 1, %g2\n"
        "  and %g2, 7, %g2\n"
        "  mov 1, %g3\n"
        "  sll %g3, %g2, %g3\n"
        "  wr %g3, %wim\n"
        "  nop\n  nop\n  nop\n"
        "  set __stack_top, %sp\n"
        "  sub %sp, 96, %sp\n" /* the callee's register save area */
        "  mov %g0, %fp\n"
        "  call cross_start\n"
        "  nop\n"
        "1: b 1b\n"
        "  nop\n"
        ".previous\n");
