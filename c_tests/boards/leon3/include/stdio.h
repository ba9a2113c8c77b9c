/* The part of <stdio.h> that the C checks use, for the LEON3 test board's runtime
 * (c_tests/boards/leon3/runtime.c): Debian has no C library for 32-bit SPARC. Both streams
 * write to the APBUART. Floating-point conversions (%e, %f, %g, %a) print the value exactly,
 * in C99's hexadecimal notation (as %a). */
#ifndef SUNSAFEPOINT_BOARD_STDIO_H
#define SUNSAFEPOINT_BOARD_STDIO_H

#include <stddef.h>

typedef struct BoardStream FILE;
extern FILE *const stdout;
extern FILE *const stderr;

int printf(const char *format, ...) __attribute__((format(printf, 1, 2)));
int fprintf(FILE *stream, const char *format, ...) __attribute__((format(printf, 2, 3)));
int fputs(const char *text, FILE *stream);
int fflush(FILE *stream);

#endif
