/* A hosted platform (Linux, Windows): the C library's stdio. */
#include <stdio.h>

#include "platform.h"

void platform_write(const char *line) { fputs(line, stdout); }

void platform_write_decimal(const double sigma[3]) {
    printf("sigma_BR = %.15f %.15f %.15f\n", sigma[0], sigma[1], sigma[2]);
}
