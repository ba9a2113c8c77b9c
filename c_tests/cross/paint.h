/* The stack painted below a function's own stack pointer, to see how many bytes a call
 * writes there: the cross test's worst paths (stack.c) and the cross benchmark
 * (benches/cross/bench.c). Inlined into the function that paints, so that nothing of this
 * file's own lies below that function's frame. */
#ifndef CROSS_PAINT_H
#define CROSS_PAINT_H

#include <stdint.h>

#define PAINT_BYTES 4096u
#define PAINT_PATTERN 0xa5a5a5a5u /* every byte 0xa5 */

static inline __attribute__((always_inline)) uintptr_t stack_pointer(void) {
    uintptr_t sp;
#if defined(__arm__) || defined(__thumb__) || defined(__aarch64__)
    __asm__ volatile("mov %0, sp" : "=r"(sp));
#elif defined(__powerpc__)
    __asm__ volatile("mr %0, 1" : "=r"(sp));
#elif defined(__riscv)
    __asm__ volatile("mv %0, sp" : "=r"(sp));
#elif defined(__sparc__)
    __asm__ volatile("mov %%sp, %0" : "=r"(sp));
#elif defined(__x86_64__)
    __asm__ volatile("mov %%rsp, %0" : "=r"(sp));
#elif defined(__i386__)
    __asm__ volatile("mov %%esp, %0" : "=r"(sp));
#else
#error "no stack pointer access for this processor"
#endif
    return sp & ~(uintptr_t)3;
}

/* Paints the PAINT_BYTES below TOP (a stack_pointer() of the caller's), word by word. */
static inline __attribute__((always_inline)) void paint_below(uintptr_t top) {
    volatile uint32_t *base = (volatile uint32_t *)(top - PAINT_BYTES);
    uint32_t k;
    for (k = 0; k < PAINT_BYTES / 4u; k++) base[k] = PAINT_PATTERN;
}

/* The bytes below TOP written since paint_below(TOP): down to the deepest one that no
 * longer holds the pattern. */
static inline __attribute__((always_inline)) uint32_t written_below(uintptr_t top) {
    volatile uint32_t *base = (volatile uint32_t *)(top - PAINT_BYTES);
    volatile uint8_t *byte;
    uint32_t k;
    for (k = 0; k < PAINT_BYTES / 4u && base[k] == PAINT_PATTERN; k++) {
    }
    for (byte = (volatile uint8_t *)&base[k];
         byte < (volatile uint8_t *)&base[PAINT_BYTES / 4u] && *byte == (uint8_t)PAINT_PATTERN; byte++) {
    }
    return (uint32_t)(top - (uintptr_t)byte);
}

#endif
