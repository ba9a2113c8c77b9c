/* Start code and platform layer for the Cortex-M targets under QEMU (mps2-an386, Cortex-M4F;
 * mps2-an500, Cortex-M7): the vector table, a reset handler that enables the FPU before any
 * floating point, and output and exit through ARM semihosting (SYS_WRITE0, SYS_EXIT). Any
 * fault (the library's panic handler traps with an undefined instruction) is reported and
 * ends the run with a failure. Linked with cortex_m.ld, -nostdlib: the library archive's
 * own compiler builtins provide memcpy and the soft-float routines. */
#include <stdint.h>

#include "platform.h"

#define SYS_WRITE0 0x04
#define SYS_EXIT 0x18
#define ADP_STOPPED_APPLICATION_EXIT 0x20026
#define ADP_STOPPED_RUNTIME_ERROR 0x20023

static uintptr_t semihosting(uintptr_t operation, uintptr_t argument) {
    register uintptr_t r0 __asm__("r0") = operation;
    register uintptr_t r1 __asm__("r1") = argument;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void platform_write(const char *text) { (void)semihosting(SYS_WRITE0, (uintptr_t)text); }

void platform_write_decimal(double x) { (void)x; }

static void __attribute__((noreturn)) stop(int ok) {
    /* QEMU exits with status 0 for ApplicationExit, 1 otherwise. */
    (void)semihosting(SYS_EXIT, ok ? ADP_STOPPED_APPLICATION_EXIT : ADP_STOPPED_RUNTIME_ERROR);
    for (;;) {
    }
}

extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[], __stack_top[];

/* Runs after reset_handler has enabled the FPU. */
void __attribute__((noreturn, used)) cross_start(void) {
    uint32_t *d = __data_start, *s = __data_load;
    while (d < __data_end) *d++ = *s++;
    for (d = __bss_start; d < __bss_end; d++) *d = 0;
    stop(cross_test_main(-1) == 0);
}

/* CPACR (0xE000ED88) bits 20-23: full access to CP10 and CP11, the FPU. In assembly, so
 * that no FPU instruction can come first. */
void __attribute__((naked, noreturn)) reset_handler(void) {
    __asm__ volatile("ldr r0, =0xE000ED88\n"
                     "ldr r1, [r0]\n"
                     "orr r1, r1, #(0xF << 20)\n"
                     "str r1, [r0]\n"
                     "dsb\n"
                     "isb\n"
                     "b cross_start\n");
}

void __attribute__((noreturn)) fault_handler(void) {
    platform_write("FAULT: processor exception (a trap, such as the panic handler's)\nEND FAILED\n");
    stop(0);
}

/* The vector table: initial stack pointer, reset, and the 14 system exceptions. */
__attribute__((section(".vectors"), used)) const uintptr_t vector_table[16] = {
    (uintptr_t)__stack_top,    (uintptr_t)reset_handler, (uintptr_t)fault_handler, (uintptr_t)fault_handler,
    (uintptr_t)fault_handler,  (uintptr_t)fault_handler, (uintptr_t)fault_handler, 0,
    0,                         0,                        0,                        (uintptr_t)fault_handler,
    (uintptr_t)fault_handler,  0,                        (uintptr_t)fault_handler, (uintptr_t)fault_handler,
};
