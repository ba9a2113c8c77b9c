/* Bare metal under QEMU: the console is ARM semihosting (examples/bare-metal/startup.c) and
 * there is no printf, so only the bit patterns are printed. */
#include "platform.h"

void console_write(const char *text); /* examples/bare-metal/startup.c */

void platform_write(const char *line) { console_write(line); }

void platform_write_decimal(const double sigma[3]) { (void)sigma; }
