/* What the example's loop (main.c) uses from its start-up code (startup.c). */
#ifndef EXAMPLE_PLATFORM_H
#define EXAMPLE_PLATFORM_H

#include <stdint.h>

void console_write(const char *text);
void systick_start(uint32_t rate_hz);
/* Sleeps (wfi) until the tick count differs from `last`. */
void wait_for_tick(uint32_t last);
extern volatile uint32_t systick_ticks;

#endif
