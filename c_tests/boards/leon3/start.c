/* Start code of a test program on the SPARC V8 LEON3 under QEMU (leon3_generic): RAM at
 * 0x40000000 (leon3.ld), the APBUART for output. _start enables the FPU (PSR.EF), marks the
 * register window above the start one invalid (WIM), sets the stack, zeroes .bss, calls main
 * and prints its status as the last line, "exit status N", which the emulator wrapper
 * (qemu.sh) turns into its own exit status. Traps stay disabled
 * (PSR.ET = 0): a trap, such as a register-window overflow deeper than six calls, puts the
 * processor in error mode, which QEMU reports and stops on; the run then fails for want of
 * its last line. At the end `ta 0` with traps disabled makes QEMU's LEON3 shut down. Linked
 * -nostdlib -ffreestanding: the library archive's compiler builtins provide memcpy, memset,
 * memcmp and the 64-bit integer routines. */
#include <stdint.h>

#include "apbuart.h"

#define APBUART_DATA (*(volatile uint32_t *)0x80000100u)
#define APBUART_STATUS (*(volatile uint32_t *)0x80000104u)
#define APBUART_TRANSMITTER_READY 0x4u

int main(void);

static char last_written = '\n';

void apbuart_put(char c) {
    while (!(APBUART_STATUS & APBUART_TRANSMITTER_READY)) {
    }
    APBUART_DATA = (uint32_t)(unsigned char)c;
    last_written = c;
}

static void put_string(const char *s) {
    while (*s) apbuart_put(*s++);
}

extern uint32_t __bss_start[], __bss_end[];

void __attribute__((used)) board_clear_bss(void) {
    uint32_t *d;
    for (d = __bss_start; d < __bss_end; d++) *d = 0;
}

void __attribute__((noreturn, used)) board_exit(int status) {
    char digits[12];
    unsigned magnitude = status < 0 ? 0u - (unsigned)status : (unsigned)status;
    int n = 0;
    if (last_written != '\n') apbuart_put('\n');
    put_string(status < 0 ? "exit status -" : "exit status ");
    do {
        digits[n++] = (char)('0' + magnitude % 10u);
        magnitude /= 10u;
    } while (magnitude != 0u);
    while (n > 0) apbuart_put(digits[--n]);
    apbuart_put('\n');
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
        "  call board_clear_bss\n"
        "  nop\n"
        "  call main\n" /* from here, not from a C frame: one register window fewer */
        "  nop\n"
        "  call board_exit\n" /* main's status, in %o0 */
        "  nop\n"
        "1: b 1b\n"
        "  nop\n"
        ".previous\n");
