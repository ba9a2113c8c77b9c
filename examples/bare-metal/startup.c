/* Start-up code of the bare-metal example for a Cortex-M4F (QEMU's mps2-an386; the cross
 * test runs it on the Cortex-M7 of mps2-an500 too, and the C checks on the Cortex-M33 of
 * mps2-an505, with c_tests/boards/mps2/an505.ld): the vector table, a reset handler that
 * enables the FPU before any floating point, initialises .data and .bss and calls main, a
 * SysTick handler that counts ticks, and ARM semihosting for the console and the exit (QEMU
 * exits with status 0 if main returned 0, 1 otherwise). A flight image has its own
 * equivalents (a BSP, an RTOS). */
#include <stdint.h>

#include "platform.h"

volatile uint32_t systick_ticks;

static uintptr_t semihosting(uintptr_t operation, uintptr_t argument) {
    register uintptr_t r0 __asm__("r0") = operation;
    register uintptr_t r1 __asm__("r1") = argument;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void console_write(const char *text) { (void)semihosting(0x04, (uintptr_t)text); } /* SYS_WRITE0 */

void stop(int ok) {
    (void)semihosting(0x18, ok ? 0x20026 : 0x20023); /* SYS_EXIT: ApplicationExit or RunTimeError */
    for (;;) {
    }
}

/* SysTick at rate_hz from the 25 MHz processor clock, interrupting. */
void systick_start(uint32_t rate_hz) {
    *(volatile uint32_t *)0xE000E014u = 25000000u / rate_hz - 1u; /* SYST_RVR */
    *(volatile uint32_t *)0xE000E018u = 0u;                       /* SYST_CVR */
    *(volatile uint32_t *)0xE000E010u = 7u; /* SYST_CSR: processor clock, interrupt, enable */
}

void wait_for_tick(uint32_t last) {
    while (systick_ticks == last) __asm__ volatile("wfi");
}

int main(void);
extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[], __stack_top[];

void __attribute__((noreturn, used)) c_start(void) {
    uint32_t *d = __data_start, *s = __data_load;
    while (d < __data_end) *d++ = *s++;
    for (d = __bss_start; d < __bss_end; d++) *d = 0;
    stop(main() == 0);
    for (;;) {
    }
}

/* CPACR bits 20-23: CP10 and CP11 (the FPU) fully accessible; in assembly, before any FPU use. */
void __attribute__((naked, noreturn)) reset_handler(void) {
    __asm__ volatile("ldr r0, =0xE000ED88\n"
                     "ldr r1, [r0]\n"
                     "orr r1, r1, #(0xF << 20)\n"
                     "str r1, [r0]\n"
                     "dsb\n"
                     "isb\n"
                     "b c_start\n");
}

void systick_handler(void) { systick_ticks++; }

/* Any processor exception but SysTick, such as the trap of the library's panic handler. */
void fault_handler(void) {
    console_write("FAULT: processor exception\n");
    stop(0);
}

__attribute__((section(".vectors"), used)) const uintptr_t vector_table[16] = {
    (uintptr_t)__stack_top,   (uintptr_t)reset_handler, (uintptr_t)fault_handler, (uintptr_t)fault_handler,
    (uintptr_t)fault_handler, (uintptr_t)fault_handler, (uintptr_t)fault_handler, 0,
    0,                        0,                        0,                        (uintptr_t)fault_handler,
    (uintptr_t)fault_handler, 0,                        (uintptr_t)fault_handler, (uintptr_t)systick_handler,
};
