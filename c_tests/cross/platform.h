/* What the cross test (check.c) needs from the machine it runs on: a way to write text.
 * hosted.c (Linux: the x86-64 host, PowerPC, RISC-V), cortex_m.c (semihosting, over the
 * bare-metal example's start code) and leon3.c (APBUART, over the LEON3 test board's start
 * code) provide it, and call cross_test_main. */
#ifndef CROSS_PLATFORM_H
#define CROSS_PLATFORM_H

/* Writes a NUL-terminated string (check.c buffers its output and flushes it in pieces). */
void platform_write(const char *text);

/* Writes x in decimal (%.17g) where a C library is at hand; nothing on bare metal. Used only
 * by the verbose dump of one case, which tests/cross/run.sh asks of the host program for the
 * first case a target gets wrong. */
void platform_write_decimal(double x);

/* Runs the policy checks and the cases; returns the number of failures. The command line is
 * `cross_check [CASE [N]]`: with CASE >= 0 it also dumps that case's inputs and outputs; with
 * N it runs the first N cases only (the object-code coverage's single-step trace). */
int cross_test_main(int argc, char **argv);

#endif
